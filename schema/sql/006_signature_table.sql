-- Viewpoint store, version 6: the harmonic signatures that queries compare get a table of their
-- own, so the server's in-memory index reads them at start-up without touching the descriptor
-- records. SQLite reads a row's columns in order, through the overflow pages of the columns before
-- the one asked for: a record of every sphere is ~18 KB (7 spheres x 642 float32), a signature of
-- two spheres at 12 bands ~1.4 KB, so at a million models start-up reads ~1.4 GB instead of ~20 GB.
CREATE TABLE signatures (
  model_id      TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  signature     BLOB NOT NULL,   -- core/similarity/harmonic_signature.h, its version inside
  signature_key TEXT NOT NULL    -- the comparer settings that made it (Comparer::signature_key)
);
INSERT INTO signatures (model_id, signature, signature_key)
  SELECT model_id, signature, signature_key FROM descriptors;

-- The descriptor records (core/similarity/descriptor.h, every sphere), one per model.
CREATE TABLE descriptor_records (
  model_id TEXT PRIMARY KEY REFERENCES models(id) ON DELETE CASCADE,
  record   BLOB NOT NULL
);
INSERT INTO descriptor_records (model_id, record) SELECT model_id, record FROM descriptors;
DROP TABLE descriptors;
ALTER TABLE descriptor_records RENAME TO descriptors;
