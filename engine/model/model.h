#pragma once
// Typed rotor / stator / contact parameters (SI), built once from a validated
// ParameterSet. Everything downstream (analytic, transient) reads these types,
// never string keys.
#include <optional>
#include <string>
#include <vector>

#include "engine/model/parameters.h"

namespace studyrun::model {

enum class RotorType { kJeffcott, kUniformBeam, kFiniteElement };
enum class BeamTheory { kTimoshenko, kEulerBernoulli };
enum class ContactLaw { kLinear, kHuntCrossley };
enum class FrictionDirection { kSlip, kFixed };
enum class StatorType { kPointMass, kRotorOnly, kNested, kModal };

const char* ToString(RotorType t);
const char* ToString(BeamTheory b);
const char* ToString(ContactLaw l);
const char* ToString(FrictionDirection d);
const char* ToString(StatorType t);

struct JeffcottRotor {
  double mass = 0;       ///< m_r [kg], > 0
  double stiffness = 0;  ///< k_r [N/m], > 0
  double damping = 0;    ///< c_r [N s/m], >= 0
};

struct UniformBeamRotor {
  double length = 0;            ///< L [m], > 0
  double diameter = 0;          ///< outer diameter [m], > 0
  double inner_diameter = 0;    ///< [m], 0 <= d_i < d
  double density = 0;           ///< rho [kg/m^3], > 0
  double youngs_modulus = 0;    ///< E [Pa], > 0
  int modes = 1;                ///< n >= 1
  std::vector<double> damping_ratio;  ///< zeta_i, one per mode, each in [0, 1)
  double contact_location = 0;  ///< b [m], 0 < b < L
  double imbalance_location = 0;  ///< [m], 0 < z < L
};

/// A finite-element rotor (contract section "Finite-element rotor"): shaft
/// sections of Nelson elements, rigid disks and isotropic bearings to ground.
struct ShaftSection {
  double length = 0;          ///< [m], > 0
  double diameter = 0;        ///< outer [m], > 0
  double inner_diameter = 0;  ///< [m], 0 <= d_i < d
  int elements = 1;           ///< equal elements in the section, >= 1
};
struct Disk {
  double location = 0;           ///< z [m] on the shaft
  double mass = 0;               ///< [kg]
  double polar_inertia = 0;      ///< I_p [kg m^2]
  double diametral_inertia = 0;  ///< I_d [kg m^2]
};
struct Bearing {
  double location = 0;   ///< z [m] on the shaft
  double stiffness = 0;  ///< [N/m]
  double damping = 0;    ///< [N s/m]
};
struct FiniteElementRotor {
  BeamTheory beam = BeamTheory::kTimoshenko;
  double density = 0;         ///< rho [kg/m^3]
  double youngs_modulus = 0;  ///< E [Pa]
  double shear_modulus = 0;   ///< G [Pa] (from the Poisson ratio when that is given)
  std::vector<ShaftSection> sections;
  std::vector<Disk> disks;
  std::vector<Bearing> bearings;
  int modes = 1;                       ///< n lowest bending modes kept
  std::vector<double> damping_ratio;   ///< modal zeta_i, one per kept mode
  bool gyroscopic = false;             ///< disks' and shaft's gyroscopic moments at the running speed
  double contact_location = 0;         ///< b [m]
  double imbalance_location = 0;       ///< [m]
  double Length() const;
};

struct Rotor {
  RotorType type = RotorType::kJeffcott;
  JeffcottRotor jeffcott;
  UniformBeamRotor beam;
  FiniteElementRotor fe;
  double radius = 0;         ///< r [m] at the rub, > 0
  double imbalance = 0;      ///< m*a [kg m], >= 0
  double polar_inertia = 0;  ///< [kg m^2], 0 = imposed speed
  double drive_torque = 0;   ///< [N m]
};

/// One layer of Bartha's nested stator: a mass and the spring and damper
/// that join it to the next layer outward (the last layer's: to ground).
struct StatorLayer {
  double mass = 0;       ///< [kg], > 0
  double stiffness = 0;  ///< [N/m], > 0
  double damping = 0;    ///< [N s/m], >= 0
};
/// One mode of a stator reduced to its modes at the contact.
struct StatorMode {
  double frequency_hz = 0;   ///< [Hz], > 0
  double modal_mass = 0;     ///< m_j [kg], > 0
  double damping_ratio = 0;  ///< zeta_j in [0, 1)
};

/// The stator (contract section "Stator types"): each type is one model,
/// the same in the analytic and the transient analysis.
struct Stator {
  double mass = 0;       ///< m_s [kg], >= 0 (point_mass; 0 = Black's massless stator, Eq. 13)
  double stiffness = 0;  ///< k_s [N/m], > 0 (point_mass, rotor_only)
  double damping = 0;    ///< c_s [N s/m], >= 0 (point_mass)
  StatorType type = StatorType::kPointMass;
  std::vector<StatorLayer> layers;  ///< nested: from the contact outward
  std::vector<StatorMode> modes;    ///< modal
};

/// Black's point-mass stator (mass 0: Eq. 13) and Yu et al.'s rotor-only one.
Stator PointMassStator(double mass, double stiffness, double damping);
Stator RotorOnlyStator(double stiffness);

struct Contact {
  double clearance = 0;  ///< C_r [m], > 0
  double friction = 0;   ///< mu [-], >= 0
  ContactLaw law = ContactLaw::kLinear;
  double stiffness = 0;  ///< k_L [N/m] or k_NL [N/m^m], > 0
  double damping = 0;    ///< c_L [N s/m] or c_NL [N s/m^(m+1)], >= 0
  double exponent = 1.5; ///< Hunt-Crossley m, > 0
  FrictionDirection friction_direction = FrictionDirection::kSlip;
  double slip_velocity = 5e-3;  ///< sgn regularisation velocity [m/s], > 0
};

struct Model {
  Rotor rotor;
  Stator stator;
  Contact contact;
};

/// One violated rule of one parameter (index into ModelParameters()).
struct ParameterIssue {
  size_t parameter;
  std::string message;
};

/// Kind and sign rule of one value of one parameter, independent of the
/// others: "" when it holds, else the violated rule ("must be > 0, got -1").
std::string CheckValue(const ParameterSpec& spec, const ParameterValue& value);

/// The kind and sign rule of one field value of a list of records.
std::string CheckField(const RecordField& field, double x);

/// Checks every rule (kind, sign, required, cross-parameter) of a full
/// assignment. Empty result = valid.
std::vector<ParameterIssue> ValidateParameters(const ParameterSet& values);

/// Builds the typed model; throws std::invalid_argument naming the key and
/// value when ValidateParameters would report an issue.
Model BuildModel(const ParameterSet& values);
/// The same for a set already known valid (a planned case: the plan checked
/// every one before the run), without checking it again.
Model BuildValidModel(const ParameterSet& values);

/// Default assignment: every parameter at its registry default (or unset).
ParameterSet DefaultParameters();

}  // namespace studyrun::model
