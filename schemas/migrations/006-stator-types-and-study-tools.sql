-- studyrun results database, schema step 6 (PRAGMA user_version 5 -> 6).
-- The stator types (point_mass, rotor_only, nested, modal) and their lists get
-- their `study_cases` columns, and `cases` shows them; the `sensitivity` table
-- holds what studyrun sensitivity computes, and `refinements` with the
-- `regime_boundaries` view what sweep.refine found. A case stored before with
-- a stator mass was a point-mass stator and keeps its hash; one with mass 0
-- (Yu et al.'s model in its transient then) keeps a NULL stator_type, and no
-- new case shares its hash.
ALTER TABLE study_cases ADD COLUMN stator_type TEXT;
ALTER TABLE study_cases ADD COLUMN stator_layers TEXT;
ALTER TABLE study_cases ADD COLUMN stator_modes TEXT;
UPDATE study_cases SET stator_type = 'point_mass' WHERE stator_mass > 0;
-- studyrun sensitivity: Sobol indices of an output over a Saltelli design's axes.
CREATE TABLE IF NOT EXISTS sensitivity (
  output      TEXT NOT NULL,     -- view.column, e.g. whip.onset_rpm
  parameter   TEXT NOT NULL,     -- the sample axis, e.g. model.contact.friction
  first_order REAL NOT NULL,     -- S_i (Saltelli 2010)
  first_low   REAL, first_high REAL,   -- 95 % bootstrap interval
  total       REAL NOT NULL,     -- ST_i (Jansen)
  total_low   REAL, total_high REAL,
  rows        INTEGER NOT NULL,  -- base rows used (those with the output everywhere)
  speed_rpm   REAL,              -- the speed of a transient output, else NULL
  PRIMARY KEY (output, parameter)
) WITHOUT ROWID;
-- sweep.refine: how each case's refinement ended.
CREATE TABLE IF NOT EXISTS refinements (
  case_id          INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  axis             TEXT NOT NULL,     -- analyses.transient.speeds_rpm
  tolerance        REAL NOT NULL,     -- axis units
  runs             INTEGER NOT NULL,  -- runs the refinement added to the case
  budget_exhausted INTEGER NOT NULL   -- 1: max_runs ended it with a boundary still wider than the tolerance
);
-- Where the regime changes between neighbouring speeds of a case, with the
-- analytic model's value for that boundary: the first band's lower edge
-- (no contact -> rolling whirl) or the whip onset (whirl -> whip).
CREATE VIEW IF NOT EXISTS all_regime_boundaries AS
  SELECT b.case_id, 'analyses.transient.speeds_rpm' AS axis, b.below_value, b.above_value, b.regime_below, b.regime_above,
         CASE
           WHEN 'backward_whip' IN (b.regime_below, b.regime_above) THEN a.onset_rpm
           WHEN 'backward_whirl' IN (b.regime_below, b.regime_above) THEN w.low_rpm
         END AS analytic_value,
         b.above_value - b.below_value AS width,
         CASE WHEN r.tolerance IS NULL THEN NULL ELSE (b.above_value - b.below_value <= r.tolerance) END AS within_tolerance,
         r.budget_exhausted
  FROM (SELECT case_id, lag(speed_rpm) OVER win AS below_value, speed_rpm AS above_value,
               lag(regime) OVER win AS regime_below, regime AS regime_above
        FROM transient_runs WINDOW win AS (PARTITION BY case_id ORDER BY speed_rpm)) b
  LEFT JOIN case_results a ON a.case_id = b.case_id
  LEFT JOIN whirl_bands w ON w.case_id = b.case_id AND w.k = 1
  LEFT JOIN refinements r ON r.case_id = b.case_id
  WHERE b.regime_below IS NOT NULL AND b.regime_below <> b.regime_above;
CREATE VIEW IF NOT EXISTS regime_boundaries AS
  SELECT v.* FROM all_regime_boundaries v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- `cases`: the columns of step 5 and the stator's (rebuilt by the runner
-- after the last step, as in step 5).
DROP VIEW IF EXISTS all_cases;
CREATE VIEW all_cases AS
  SELECT c.case_id, c.study, coalesce(o.status, 'pending') AS status, o.error,
         c.rotor_type, c.rotor_mass, c.rotor_stiffness, c.rotor_damping, c.rotor_length, c.rotor_diameter,
         c.rotor_inner_diameter, c.rotor_density, c.rotor_youngs_modulus, c.rotor_modes, c.rotor_damping_ratio,
         c.rotor_contact_location, c.rotor_radius, c.rotor_imbalance, c.rotor_imbalance_location,
         c.rotor_polar_inertia, c.rotor_drive_torque, c.stator_mass, c.stator_stiffness, c.stator_damping,
         c.contact_clearance, c.contact_friction, c.contact_law, c.contact_stiffness, c.contact_damping,
         c.contact_exponent, c.contact_friction_direction, c.contact_slip_velocity,
         c.rotor_beam, c.rotor_material_density, c.rotor_material_youngs_modulus, c.rotor_material_shear_modulus,
         c.rotor_material_poisson_ratio, c.rotor_sections, c.rotor_disks, c.rotor_bearings, c.rotor_gyroscopic,
         c.stator_type, c.stator_layers, c.stator_modes,
         c.rotor_mass AS rotor_mass_kg, c.rotor_stiffness AS rotor_stiffness_n_per_m,
         c.rotor_damping AS rotor_damping_n_s_per_m, c.rotor_length AS rotor_length_m,
         c.rotor_diameter AS rotor_diameter_m, c.rotor_inner_diameter AS rotor_inner_diameter_m,
         c.rotor_density AS rotor_density_kg_per_m3, c.rotor_youngs_modulus AS rotor_youngs_modulus_pa,
         c.rotor_contact_location AS rotor_contact_location_m, c.rotor_radius AS rotor_radius_m,
         c.rotor_imbalance AS rotor_imbalance_kg_m, c.rotor_imbalance_location AS rotor_imbalance_location_m,
         c.rotor_polar_inertia AS rotor_polar_inertia_kg_m2, c.rotor_drive_torque AS rotor_drive_torque_n_m,
         c.stator_mass AS stator_mass_kg, c.stator_stiffness AS stator_stiffness_n_per_m,
         c.stator_damping AS stator_damping_n_s_per_m, c.contact_clearance AS contact_clearance_m,
         c.contact_slip_velocity AS contact_slip_velocity_m_per_s,
         c.rotor_material_density AS rotor_material_density_kg_per_m3,
         c.rotor_material_youngs_modulus AS rotor_material_youngs_modulus_pa,
         c.rotor_material_shear_modulus AS rotor_material_shear_modulus_pa,
         c.hash, c.plan_index, o.run_id, o.elapsed_s
  FROM study_cases c LEFT JOIN case_results o ON o.case_id = c.case_id;
DROP VIEW IF EXISTS cases;
CREATE VIEW cases AS SELECT v.* FROM all_cases v
  WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
