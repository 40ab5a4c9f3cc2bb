-- Viewpoint store on PostgreSQL, version 1: the tables of SQLite's version 6 (schema/sql), shared by
-- every server of a deployment. Files, thumbnails and descriptors are bytea, so nodes share nothing
-- but the database. A model row exists only once all its rows are written (one transaction).

CREATE TABLE models (
  id                 TEXT PRIMARY KEY,
  name               TEXT NOT NULL,
  content_hash       TEXT NOT NULL UNIQUE,
  format             TEXT NOT NULL,
  created_at         TEXT NOT NULL
                       DEFAULT to_char(now() AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS"Z"'),
  file_size          BIGINT NOT NULL,
  triangles          BIGINT NOT NULL,
  vertices           BIGINT NOT NULL,
  area               DOUBLE PRECISION NOT NULL,
  input_triangles    BIGINT NOT NULL,
  degenerate_dropped BIGINT NOT NULL,
  center_x           DOUBLE PRECISION NOT NULL,
  center_y           DOUBLE PRECISION NOT NULL,
  center_z           DOUBLE PRECISION NOT NULL,
  radius             DOUBLE PRECISION NOT NULL,
  viewpoints         INTEGER NOT NULL,
  width              INTEGER NOT NULL,
  height             INTEGER NOT NULL,
  h_o                DOUBLE PRECISION NOT NULL,
  h_o_given_v        DOUBLE PRECISION NOT NULL,
  i_vo               DOUBLE PRECISION NOT NULL,
  up_axis            TEXT NOT NULL DEFAULT '+Y'
                       CHECK (up_axis IN ('+X', '-X', '+Y', '-Y', '+Z', '-Z'))
);

CREATE TABLE model_files (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  bytes    BYTEA NOT NULL
);

CREATE TABLE descriptors (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  record   BYTEA NOT NULL
);

CREATE TABLE signatures (
  seq           BIGSERIAL UNIQUE,  -- storage order for the index load
  model_id      TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  signature     BYTEA NOT NULL,
  signature_key TEXT NOT NULL
);

CREATE TABLE best_views (
  model_id     TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  rank         INTEGER NOT NULL,
  viewpoint_id INTEGER NOT NULL,
  x            DOUBLE PRECISION NOT NULL,
  y            DOUBLE PRECISION NOT NULL,
  z            DOUBLE PRECISION NOT NULL,
  vmi_merged   DOUBLE PRECISION NOT NULL,
  ratio        DOUBLE PRECISION NOT NULL,
  PRIMARY KEY (model_id, rank)
);

CREATE TABLE thumbnails (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  png      BYTEA NOT NULL
);

CREATE TABLE model_geometry (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  ply      BYTEA NOT NULL
);

CREATE TABLE vertex_values (
  model_id TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind     TEXT NOT NULL CHECK (kind IN ('saliency', 'ao', 'pmi')),
  vals     BYTEA NOT NULL,
  PRIMARY KEY (model_id, kind)
);

CREATE TABLE viewpoint_values (
  model_id TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind     TEXT NOT NULL CHECK (kind IN ('unstability')),
  vals     BYTEA NOT NULL,
  PRIMARY KEY (model_id, kind)
);

CREATE TABLE tours (
  model_id     TEXT NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  kind         TEXT NOT NULL CHECK (kind IN ('guided', 'exploratory')),
  step         INTEGER NOT NULL,
  viewpoint_id INTEGER NOT NULL,
  PRIMARY KEY (model_id, kind, step)
);

-- Jobs are claimed by workers with SELECT ... FOR UPDATE SKIP LOCKED under a lease: a running job
-- whose lease_until has passed (its worker died) is claimed again, at most a few attempts.
CREATE TABLE jobs (
  id           BIGSERIAL PRIMARY KEY,
  model_id     TEXT NOT NULL,
  name         TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  format_hint  TEXT NOT NULL,
  state        TEXT NOT NULL CHECK (state IN ('pending', 'running', 'done', 'failed')),
  progress     DOUBLE PRECISION NOT NULL DEFAULT 0,
  error        TEXT,
  upload       BYTEA,
  geometry     BYTEA,
  kind         TEXT NOT NULL DEFAULT 'ingest' CHECK (kind IN ('ingest', 'reanalyze', 'thumbnail')),
  up_axis      TEXT CHECK (up_axis IS NULL OR up_axis IN ('+X', '-X', '+Y', '-Y', '+Z', '-Z')),
  lease_owner  TEXT,
  lease_until  TIMESTAMPTZ,
  attempts     INTEGER NOT NULL DEFAULT 0,
  created_at   TIMESTAMPTZ NOT NULL DEFAULT now(),
  updated_at   TIMESTAMPTZ NOT NULL DEFAULT now()
);
CREATE INDEX jobs_by_state ON jobs(state);
CREATE INDEX jobs_by_hash ON jobs(content_hash);

-- Every change the in-memory indexes follow, in commit order of seq: a model (its signature) added
-- or replaced, renamed, or deleted. Triggers write it and NOTIFY model_changes; a server catches up
-- by seq after a reconnect. The trigger takes one transaction-scoped advisory lock first, so seqs
-- become visible in their order (a follower that has read seq N never meets a smaller one later);
-- writers of models are serialized from their first change to their commit, a few milliseconds.
CREATE TABLE model_changes (
  seq      BIGSERIAL PRIMARY KEY,
  model_id TEXT NOT NULL,
  deleted  BOOLEAN NOT NULL
);

CREATE FUNCTION note_model_change() RETURNS trigger AS $$
BEGIN
  PERFORM pg_advisory_xact_lock(1450659956);
  IF TG_OP = 'DELETE' THEN
    INSERT INTO model_changes (model_id, deleted) VALUES (OLD.id, TRUE);
  ELSIF TG_TABLE_NAME = 'signatures' THEN
    INSERT INTO model_changes (model_id, deleted) VALUES (NEW.model_id, FALSE);
  ELSE
    INSERT INTO model_changes (model_id, deleted) VALUES (NEW.id, FALSE);
  END IF;
  PERFORM pg_notify('model_changes', '');
  RETURN NULL;
END;
$$ LANGUAGE plpgsql;

CREATE TRIGGER signature_changed AFTER INSERT OR UPDATE ON signatures
  FOR EACH ROW EXECUTE FUNCTION note_model_change();
CREATE TRIGGER model_renamed AFTER UPDATE OF name ON models
  FOR EACH ROW EXECUTE FUNCTION note_model_change();
CREATE TRIGGER model_deleted AFTER DELETE ON models
  FOR EACH ROW EXECUTE FUNCTION note_model_change();
