-- Viewpoint store, version 2: the tours over the viewpoint sphere, per-viewpoint unstability and
-- per-vertex polygonal mutual information. Models stored before this version have none of these rows.

-- Per-viewpoint values beyond the descriptor: viewpoint unstability U(v), float64 little-endian.
CREATE TABLE viewpoint_values (
  model_id TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind     TEXT NOT NULL CHECK (kind IN ('unstability')),
  vals     BLOB NOT NULL,
  PRIMARY KEY (model_id, kind)
);

-- The guided and exploratory tours, one row per step.
CREATE TABLE tours (
  model_id     TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind         TEXT NOT NULL CHECK (kind IN ('guided', 'exploratory')),
  step         INTEGER NOT NULL,
  viewpoint_id INTEGER NOT NULL,
  PRIMARY KEY (model_id, kind, step)
);

-- vertex_values gains the kind 'pmi'; SQLite cannot alter a CHECK, so the table is rebuilt.
CREATE TABLE vertex_values_v2 (
  model_id TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind     TEXT NOT NULL CHECK (kind IN ('saliency', 'ao', 'pmi')),
  vals     BLOB NOT NULL,
  PRIMARY KEY (model_id, kind)
);
INSERT INTO vertex_values_v2 (model_id, kind, vals) SELECT model_id, kind, vals FROM vertex_values;
DROP TABLE vertex_values;
ALTER TABLE vertex_values_v2 RENAME TO vertex_values;
