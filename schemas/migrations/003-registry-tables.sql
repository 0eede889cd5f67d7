-- studyrun results database, schema step 3 (PRAGMA user_version 2 -> 3).
-- The registries the data is read with. `parameters` gives every model
-- column its path, unit, rule and meaning; `regimes` the transient regimes.
-- Refreshed from the engine's registries by every run.
CREATE TABLE IF NOT EXISTS parameters (
  path        TEXT PRIMARY KEY,   -- key in a study file, e.g. model.rotor.mass
  column_name TEXT NOT NULL,      -- its column in `cases`
  kind        TEXT NOT NULL,      -- real, integer, word, real_or_list
  unit        TEXT NOT NULL,      -- SI unit, '' for dimensionless
  rule        TEXT NOT NULL,      -- '> 0', '>= 0' or ''
  default_value TEXT,             -- NULL: required (or derived)
  applies_to  TEXT NOT NULL,      -- all, jeffcott, uniform_beam
  meaning     TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS regimes (
  name    TEXT PRIMARY KEY,       -- as in transient.regime
  i       INTEGER NOT NULL,       -- display order
  meaning TEXT NOT NULL
) WITHOUT ROWID;
