-- Viewpoint store on PostgreSQL, version 2: the index of SQLite's version 7, for GET /api/models
-- in pages (oldest first, keyset on created_at, id).
CREATE INDEX models_by_creation ON models(created_at, id);
