-- Viewpoint store, version 5: each model's up axis, the axis its pictures (thumbnail, best-view
-- pictures, the web viewer) stand it on. Models stored before this version were drawn with +Z up,
-- so that is what they get; a PATCH changes it and draws the thumbnail again. Descriptors do not
-- depend on it.
ALTER TABLE models ADD COLUMN up_axis TEXT NOT NULL DEFAULT '+Z'
  CHECK (up_axis IN ('+X', '-X', '+Y', '-Y', '+Z', '-Z'));

-- A job ingests an upload ('ingest', with the up axis its thumbnail is drawn with) or draws a
-- stored model's thumbnail again after its up axis changed ('thumbnail', no upload).
ALTER TABLE jobs ADD COLUMN kind TEXT NOT NULL DEFAULT 'ingest' CHECK (kind IN ('ingest', 'thumbnail'));
ALTER TABLE jobs ADD COLUMN up_axis TEXT;
