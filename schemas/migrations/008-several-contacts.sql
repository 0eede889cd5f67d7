-- studyrun results database, schema step 8 (PRAGMA user_version 7 -> 8).

-- (several contacts: the model) A case's contacts after the first
-- (model.contacts[1], [2], ...; the first is the one-contact shorthand's
-- columns) are one JSON list of records, as the rotor's lists are.
ALTER TABLE study_cases ADD COLUMN more_contacts TEXT;

-- (transient with several contacts) Every contact of a completed transient
-- run, each over the run's settled window: its own precession (of its e_k =
-- Z_r(b_k) - Z_s,k), regime (the run's rules on its own contact fraction,
-- precession and slip), contact fraction and normal forces; contact counts
-- from 1 (contact 1 = model.contacts[0], the one-contact shorthand's). A
-- one-contact run has its one row too, equal to its transient row. The
-- `transient` row stays the run's overall answer: the most severe contact's
-- regime and that contact's numbers (README, "Several contacts"). Failed runs
-- have no rows here. New table and views only: nothing else is recreated.
CREATE TABLE IF NOT EXISTS transient_contact_runs (
  case_id             INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm           REAL NOT NULL,     -- the run's key, as in transient_runs
  contact             INTEGER NOT NULL,  -- 1 = model.contacts[0]
  precession_hz       REAL,              -- signed; NULL: no contact in the window
  regime              TEXT NOT NULL,
  contact_fraction    REAL NOT NULL,
  mean_normal_force_n REAL NOT NULL,
  peak_normal_force_n REAL NOT NULL,
  slip_ratio          REAL,              -- NULL: no contact in the window
  mean_eccentricity   REAL NOT NULL,     -- mean |e_k| / C_r,k
  PRIMARY KEY (case_id, speed_rpm, contact)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_transient_contacts AS
  SELECT case_id, speed_rpm, contact, precession_hz, regime, contact_fraction, mean_normal_force_n, peak_normal_force_n,
         slip_ratio, mean_eccentricity
  FROM transient_contact_runs;
CREATE VIEW IF NOT EXISTS transient_contacts AS
  SELECT v.* FROM all_transient_contacts v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- (end transient with several contacts)
