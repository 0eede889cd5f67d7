-- studyrun results database, schema step 8 (PRAGMA user_version 7 -> 8).

-- (several contacts: the model) A case's contacts after the first
-- (model.contacts[1], [2], ...; the first is the one-contact shorthand's
-- columns) are one JSON list of records, as the rotor's lists are.
ALTER TABLE study_cases ADD COLUMN more_contacts TEXT;
