-- Viewpoint store, version 1. A model row exists only once all its descriptors are written (one
-- transaction); jobs are rows so that pending work survives a restart.

CREATE TABLE models (
  id                 TEXT PRIMARY KEY,          -- first 16 hex digits of the content's SHA-1
  name               TEXT NOT NULL,
  content_hash       TEXT NOT NULL UNIQUE,      -- SHA-1 of the uploaded bytes, hex
  format             TEXT NOT NULL,             -- obj, off, ply, stl, gltf, glb
  created_at         TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
  file_size          INTEGER NOT NULL,
  triangles          INTEGER NOT NULL,
  vertices           INTEGER NOT NULL,
  area               REAL NOT NULL,             -- surface area after normalization to the unit sphere
  input_triangles    INTEGER NOT NULL,
  degenerate_dropped INTEGER NOT NULL,
  center_x           REAL NOT NULL,             -- smallest enclosing sphere of the original mesh
  center_y           REAL NOT NULL,
  center_z           REAL NOT NULL,
  radius             REAL NOT NULL,
  viewpoints         INTEGER NOT NULL,          -- analysis settings
  width              INTEGER NOT NULL,
  height             INTEGER NOT NULL,
  h_o                REAL NOT NULL,             -- channel totals H(O), H(O|V), I(V,O)
  h_o_given_v        REAL NOT NULL,
  i_vo               REAL NOT NULL
);

CREATE TABLE model_files (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  bytes    BLOB NOT NULL
);

-- Per-viewpoint spheres and the rotation-invariant features, float64 little-endian arrays.
CREATE TABLE descriptors (
  model_id       TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  vmi_sphere     BLOB NOT NULL,
  saliency_sphere BLOB NOT NULL,
  features       BLOB NOT NULL
);

CREATE TABLE best_views (
  model_id     TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  rank         INTEGER NOT NULL,
  viewpoint_id INTEGER NOT NULL,
  x            REAL NOT NULL,
  y            REAL NOT NULL,
  z            REAL NOT NULL,
  vmi_merged   REAL NOT NULL,
  ratio        REAL NOT NULL,
  PRIMARY KEY (model_id, rank)
);

CREATE TABLE thumbnails (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  png      BLOB NOT NULL
);

-- Per-vertex values of the normalized mesh: mesh saliency and information-theoretic AO.
CREATE TABLE vertex_values (
  model_id TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind     TEXT NOT NULL CHECK (kind IN ('saliency', 'ao')),
  vals     BLOB NOT NULL,
  PRIMARY KEY (model_id, kind)
);

CREATE TABLE jobs (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,
  model_id     TEXT NOT NULL,                  -- the id the model will have (no foreign key: not yet)
  name         TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  format_hint  TEXT NOT NULL,
  state        TEXT NOT NULL CHECK (state IN ('pending', 'running', 'done', 'failed')),
  progress     REAL NOT NULL DEFAULT 0,
  error        TEXT,
  upload       BLOB,                           -- the bytes to ingest; dropped once the job ends
  created_at   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
  updated_at   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);
CREATE INDEX jobs_by_state ON jobs(state);
CREATE INDEX jobs_by_hash ON jobs(content_hash);
