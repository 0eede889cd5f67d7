-- studyrun results database, schema step 8 (PRAGMA user_version 7 -> 8).

-- (several contacts: the model) A case's contacts after the first
-- (model.contacts[1], [2], ...; the first is the one-contact shorthand's
-- columns) are one JSON list of records, as the rotor's lists are.
ALTER TABLE study_cases ADD COLUMN more_contacts TEXT;

-- (anisotropic supports: issue 22, analytic on anisotropic supports) --------
-- On anisotropic or cross-coupled bearings and seals Black's circular orbit
-- is an approximation (the backward directional receptance a_b + beta); each
-- analytic result stores how far to trust it: the largest ellipticity
-- |a_fb| / |a_b + beta| of the contact gap's orbit over the whirl bands (the
-- whole sweep when there is none), NULL for isotropic supports and for rows
-- written before this step. This part adds the column to all_analytic and
-- analytic, recreated from step 7's definitions (another part extending these
-- two views must join this one).
ALTER TABLE case_results ADD COLUMN anisotropy_coupling REAL;

DROP VIEW IF EXISTS analytic;
DROP VIEW IF EXISTS all_analytic;
CREATE VIEW all_analytic AS
  SELECT o.case_id, o.max_frequency_hz, o.band_count, o.whip_hz, o.onset_rpm, o.sign_change_hz,
         o.friction_threshold, o.friction_threshold_hz,
         coalesce(o.whip_search,
                  CASE
                    WHEN o.whip_hz IS NOT NULL THEN 'found'
                    WHEN o.sign_change_hz IS NULL
                         OR EXISTS (SELECT 1 FROM whirl_bands b WHERE b.case_id = o.case_id AND b.clipped = 1) THEN 'beyond_sweep'
                    ELSE 'none'
                  END) AS whip_search,
         o.whip_search_reason, o.suggested_max_frequency_hz,
         o.friction_threshold AS first_band_friction_threshold,
         o.any_band_friction_threshold, o.any_band_friction_threshold_hz,
         (o.whip_hz IS NOT NULL) AS whip_found,
         o.whip_mode_k, o.whip_mode_hz, o.whip_mode_pinned_hz, o.whip_mode_share, o.coincidence, o.coincidence_reason,
         o.anisotropy_coupling
  FROM case_results o WHERE o.band_count IS NOT NULL;
CREATE VIEW analytic AS SELECT v.* FROM all_analytic v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
