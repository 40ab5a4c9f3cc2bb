-- Viewpoint store, version 5: each model's up axis, the axis its pictures (thumbnail, best-view
-- pictures, the web viewer) stand it on. Models stored before this version were drawn with +Z up,
-- so that is what they get; a PATCH changes it and draws the thumbnail again. Descriptors do not
-- depend on it.
ALTER TABLE models ADD COLUMN up_axis TEXT NOT NULL DEFAULT '+Z'
  CHECK (up_axis IN ('+X', '-X', '+Y', '-Y', '+Z', '-Z'));

-- Jobs gain the kind 'thumbnail' (draw a stored model's thumbnail again after its up axis
-- changed; no upload) and the up axis an ingestion draws its thumbnail with (NULL: the format's
-- convention). SQLite cannot alter a CHECK, so the table is rebuilt with every kind a job may have
-- (version 3 added 'ingest' and 'reanalyze'; version 4 the validated upload's geometry).
CREATE TABLE jobs_v5 (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,
  model_id     TEXT NOT NULL,
  name         TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  format_hint  TEXT NOT NULL,
  state        TEXT NOT NULL CHECK (state IN ('pending', 'running', 'done', 'failed')),
  progress     REAL NOT NULL DEFAULT 0,
  error        TEXT,
  upload       BLOB,
  created_at   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
  updated_at   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
  kind         TEXT NOT NULL DEFAULT 'ingest' CHECK (kind IN ('ingest', 'reanalyze', 'thumbnail')),
  up_axis      TEXT CHECK (up_axis IS NULL OR up_axis IN ('+X', '-X', '+Y', '-Y', '+Z', '-Z')),
  geometry     BLOB
);
INSERT INTO jobs_v5 (id, model_id, name, content_hash, format_hint, state, progress, error, upload,
                     created_at, updated_at, kind, geometry)
  SELECT id, model_id, name, content_hash, format_hint, state, progress, error, upload,
         created_at, updated_at, kind, geometry
  FROM jobs;
DROP TABLE jobs;
ALTER TABLE jobs_v5 RENAME TO jobs;
CREATE INDEX jobs_by_state ON jobs(state);
CREATE INDEX jobs_by_hash ON jobs(content_hash);
