-- Viewpoint store, version 3: one versioned descriptor record per model (every sphere of the
-- channel: core/similarity/descriptor.h, its version inside), and the harmonic signature that
-- queries compare (core/similarity/harmonic_signature.h) with the key of the comparer settings
-- that made it; a server whose settings differ remakes signatures from the records at start-up.
-- Models stored before this version keep their old spheres in legacy_descriptors until a
-- reanalysis job, run from their stored original file, writes their record.
ALTER TABLE descriptors RENAME TO legacy_descriptors;

CREATE TABLE descriptors (
  model_id      TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  record        BLOB NOT NULL,
  signature     BLOB NOT NULL,
  signature_key TEXT NOT NULL
);

-- A job ingests an upload ('ingest') or recomputes a stored model's descriptor ('reanalyze').
ALTER TABLE jobs ADD COLUMN kind TEXT NOT NULL DEFAULT 'ingest'
  CHECK (kind IN ('ingest', 'reanalyze'));
