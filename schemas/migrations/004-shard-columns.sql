-- studyrun results database, schema step 4 (PRAGMA user_version 3 -> 4).
-- A run records which shard of its plan it ran (NULL: the whole plan), so
-- that merge can tell the shards of one plan apart.
ALTER TABLE runs ADD COLUMN shard_index INTEGER;  -- K of --shard K/N (1-based)
ALTER TABLE runs ADD COLUMN shard_count INTEGER;  -- N
