-- Viewpoint store, version 7: GET /api/models lists the models in pages, oldest first, each page
-- after the last model of the one before (keyset); this index makes a page read only its own rows
-- at any size of the library, where ordering a million models for every page took seconds.
CREATE INDEX models_by_creation ON models(created_at, id);
