-- Viewpoint store, version 4: the analysed geometry of every model, kept so that
-- GET /api/models/{id}/geometry never parses the original file again, and the file's identity.
-- Models stored before this version get their geometry on its first request (computed once, then
-- stored).

-- Binary little-endian PLY of the mesh as the loader read it (welded vertices in its order,
-- degenerate triangles dropped): the vertices the per-vertex values index.
CREATE TABLE model_geometry (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  ply      BLOB NOT NULL
);

-- The geometry of the validated upload, written when the job is created so that ingestion does
-- not parse the file once more for it; dropped once the job ends, like the upload.
ALTER TABLE jobs ADD COLUMN geometry BLOB;

-- "VwPt": the server recognises its own database by this before touching a file.
PRAGMA application_id = 1450659956;
