#pragma once
// Typed rotor / stator / contact parameters (SI), built once from a validated
// ParameterSet. Everything downstream (analytic, transient) reads these types,
// never string keys. Each struct lists its fields once in its Serialize (the
// model's form, form.h): the parameter registry and the builder walk it.
#include <array>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/model/form.h"
#include "engine/model/parameters.h"

namespace studyrun::model {

enum class BeamTheory { kTimoshenko, kEulerBernoulli };
enum class ContactLaw { kLinear, kHuntCrossley };
enum class FrictionDirection { kSlip, kFixed };

template <>
struct Words<BeamTheory> {
  static constexpr std::array<std::string_view, 2> kList = {"timoshenko", "euler_bernoulli"};
};
template <>
struct Words<ContactLaw> {
  static constexpr std::array<std::string_view, 2> kList = {"linear", "hunt_crossley"};
};
template <>
struct Words<FrictionDirection> {
  static constexpr std::array<std::string_view, 2> kList = {"slip", "fixed"};
};

const char* ToString(BeamTheory b);
const char* ToString(ContactLaw l);
const char* ToString(FrictionDirection d);

// Fields that several kinds share (one parameter each): listed once here.
namespace fields {
// The modal analysis keeps at most 64 modes; a damping ratio below 1 keeps a
// mode underdamped (a frequency of its own).
inline const Field kModes{"", Rule::Between(0, false, 64, true), "number n of bending modes kept"};
inline const Field kDampingRatio{"", Rule::Between(0, true, 1, false),
                                 "modal damping ratio zeta_i (underdamped: < 1): one value for every mode, or a list of n",
                                 0.0};
// A rotor's radius at a rub: (0, 100 m] (the largest hydro-generator rotors
// are about 10 m across; 1e300 would make the rolling precession omega r / C_r
// unbounded and a transient crawl).
inline constexpr Rule kRadiusRule = Rule::Between(0, false, 100, true);
inline const Field kContactLocation{"m", Rule::kPositive, "contact location b, from one end (z = 0), on the rotor"};
inline const Field kImbalanceLocation{"m", Rule::kPositive,
                                      "axial location of the imbalance (default: the contact location)", {}, true,
                                      "contact_location"};
inline const Field kStatorStiffness{"N/m", Rule::kPositive, "stator stiffness k_s"};
inline const Field kStatorMass{"kg", Rule::kNonNegative,
                               "stator mass m_s (point_mass: 0 = Black's massless stator, Eq. 13: it deflects under "
                               "normal and friction force; seal: the ring's mass, > 0)"};
inline const Field kStatorDamping{"N s/m", Rule::kNonNegative, "stator damping c_s", 0.0};
/// A mass on a spring and damper to ground: the point-mass and seal stators' fields.
template <class Archive>
void VisitMassOnMount(Archive* a, double* mass, double* stiffness, double* damping) {
  a->Visit("mass", mass, kStatorMass);
  a->Visit("stiffness", stiffness, kStatorStiffness);
  a->Visit("damping", damping, kStatorDamping);
}
}  // namespace fields

/// A stator type's own rule that its fields' rules cannot say: the key
/// below `stator.` (or `rotor.`) it concerns, and the violated rule.
struct KindIssue {
  std::string_view key;
  std::string message;
};
using KindIssues = std::vector<KindIssue>;

struct JeffcottRotor {
  static constexpr std::string_view kWord = "jeffcott";
  double mass = 0;       ///< m_r [kg], > 0
  double stiffness = 0;  ///< k_r [N/m], > 0
  double damping = 0;    ///< c_r [N s/m], >= 0
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("mass", &mass, {"kg", Rule::kPositive, "Jeffcott rotor mass m_r"});
    a->Visit("stiffness", &stiffness, {"N/m", Rule::kPositive, "Jeffcott rotor stiffness k_r"});
    a->Visit("damping", &damping, {"N s/m", Rule::kNonNegative, "Jeffcott rotor damping c_r", 0.0});
  }
};

struct UniformBeamRotor {
  static constexpr std::string_view kWord = "uniform_beam";
  double length = 0;            ///< L [m], > 0
  double diameter = 0;          ///< outer diameter [m], > 0
  double inner_diameter = 0;    ///< [m], 0 <= d_i < d
  double density = 0;           ///< rho [kg/m^3], > 0
  double youngs_modulus = 0;    ///< E [Pa], > 0
  int modes = 1;                ///< n >= 1
  std::vector<double> damping_ratio;  ///< zeta_i, one per mode, each in [0, 1)
  double contact_location = 0;  ///< b [m], 0 < b < L
  double imbalance_location = 0;  ///< [m], 0 < z < L
  /// The locations of the contacts after the first (Model::more_contacts),
  /// set by the builder, never read from a study: the modal rotor gives its
  /// shapes there too (ModalRotor::more_contact_shapes).
  std::vector<double> more_contact_locations;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("length", &length, {"m", Rule::kPositive, "beam length L"});
    a->Visit("diameter", &diameter, {"m", Rule::kPositive, "outer diameter"});
    a->Visit("inner_diameter", &inner_diameter, {"m", Rule::kNonNegative, "inner diameter, 0 = solid", 0.0});
    a->Visit("density", &density, {"kg/m^3", Rule::kPositive, "density rho"});
    a->Visit("youngs_modulus", &youngs_modulus, {"Pa", Rule::kPositive, "Young's modulus E"});
    a->Visit("modes", &modes, fields::kModes);
    a->VisitPerMode("damping_ratio", &damping_ratio, fields::kDampingRatio);
    a->Visit("contact_location", &contact_location, fields::kContactLocation);
    a->Visit("imbalance_location", &imbalance_location, fields::kImbalanceLocation);
  }
};

/// A finite-element rotor (contract section "Finite-element rotor"): shaft
/// sections of Nelson elements, rigid disks and isotropic bearings to ground.
struct ShaftSection {
  double length = 0;          ///< [m], > 0
  double diameter = 0;        ///< outer [m], > 0
  double inner_diameter = 0;  ///< [m], 0 <= d_i < d
  int elements = 1;           ///< equal elements in the section, >= 1
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("length", &length, {"m", Rule::kPositive, "segment length"});
    a->Visit("diameter", &diameter, {"m", Rule::kPositive, "outer diameter"});
    a->Visit("inner_diameter", &inner_diameter, {"m", Rule::kNonNegative, "inner diameter, 0 = solid", 0.0});
    a->Visit("elements", &elements, {"", Rule::kPositive, "equal shaft elements in the segment", 1.0});
  }
};
/// A rigid disk lumped at a node: its mass and inertias, or its geometry
/// (width, outer and inner diameter, and a density, the shaft's unless
/// given), from which disk_geometry.h derives them; a mass alone is a point
/// mass. Geometry fields came after the first four: a record that leaves them
/// 0 hashes as before.
struct Disk {
  double location = 0;           ///< z [m] on the shaft
  double mass = 0;               ///< [kg]
  double polar_inertia = 0;      ///< I_p [kg m^2]
  double diametral_inertia = 0;  ///< I_d [kg m^2]
  double width = 0, outer_diameter = 0, inner_diameter = 0;  ///< [m]
  double density = 0;            ///< [kg/m^3], 0 = the shaft's
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("location", &location, {"m", Rule::kNonNegative, "axial position z"});
    a->Visit("mass", &mass, {"kg", Rule::kNonNegative, "disk mass (or its geometry below)", 0.0});
    a->Visit("polar_inertia", &polar_inertia, {"kg m^2", Rule::kNonNegative, "polar moment of inertia I_p", 0.0});
    a->Visit("diametral_inertia", &diametral_inertia,
             {"kg m^2", Rule::kNonNegative, "diametral moment of inertia I_d", 0.0});
    a->Visit("width", &width,
             {"m", Rule::kNonNegative,
              "axial width w: with outer_diameter, m = rho pi w (do^2 - di^2) / 4, I_p = m (do^2 + di^2) / 8, "
              "I_d = I_p / 2 + m w^2 / 12",
              0.0});
    a->Visit("outer_diameter", &outer_diameter, {"m", Rule::kNonNegative, "outer diameter do (geometry)", 0.0});
    a->Visit("inner_diameter", &inner_diameter, {"m", Rule::kNonNegative, "bore di (geometry), < do", 0.0});
    a->Visit("density", &density, {"kg/m^3", Rule::kNonNegative, "disk density (geometry; 0 = the shaft's)", 0.0});
  }
};
/// A bearing or a seal: a linear spring and damper to ground at one node,
/// the force on the shaft f = -K (x, y) - C (x', y') with the eight
/// coefficients K = [kxx kxy; kyx kyy], C = [cxx cxy; cyx cyy] (Friswell et
/// al. 2010, Eq. 5.109). `stiffness`/`damping` are the isotropic shorthand of
/// the first release (kxx = kyy, cxx = cyy, no cross terms); a record names
/// the shorthand or the eight, not both (bearing_coefficients.h resolves
/// them). Fields added after the shorthand are 0 when unnamed, and a record
/// that leaves them all at 0 hashes as before (case_encoding.cc).
struct Bearing {
  double location = 0;   ///< z [m] on the shaft
  double stiffness = 0;  ///< [N/m] isotropic shorthand
  double damping = 0;    ///< [N s/m] isotropic shorthand
  double kxx = 0, kxy = 0, kyx = 0, kyy = 0;  ///< [N/m]
  double cxx = 0, cxy = 0, cyx = 0, cyy = 0;  ///< [N s/m]
  /// A table against running speed (`speeds_rpm` and a list per coefficient
  /// in the study file) is held as rows, one record each: table_rows (R, on
  /// each of R consecutive records; 0 = constants), speed_rpm (the row's
  /// speed) and hold (1 = extrapolate: hold). The builder folds the rows into
  /// the first record's `table` (bearing_coefficients.h reads it).
  double table_rows = 0, speed_rpm = 0, hold = 0;
  /// A pedestal under the bearing (mass 0: none): the bearing joins the shaft
  /// to a mass m_p held to ground by its own spring k_p and damper c_p, in
  /// series (the casing's compliance), the same in x and y. The two-plane
  /// model holds it (its two degrees of freedom); a seal takes none.
  double pedestal_mass = 0, pedestal_stiffness = 0, pedestal_damping = 0;
  bool HasPedestal() const { return pedestal_mass > 0 || pedestal_stiffness > 0 || pedestal_damping > 0; }
  struct Table {
    std::vector<double> speeds_rpm;                ///< strictly increasing, >= 2 rows
    std::vector<std::array<double, 10>> values;    ///< stiffness, damping, kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy per row
    bool hold = false;                             ///< outside the speeds: the end row's values, else refused
  };
  std::optional<Table> table;  ///< set by the builder, never read from a study
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("location", &location, {"m", Rule::kNonNegative, "axial position z"});
    // Stiffnesses beyond 1e20 N/m are rigid many times over, and would swamp
    // the shaft's entries of the stiffness matrix in double precision.
    constexpr Rule kStiffness = Rule::Between(-1e20, true, 1e20, true);
    constexpr Rule kDirectStiffness = Rule::Between(0, true, 1e20, true);
    a->Visit("stiffness", &stiffness, {"N/m", kDirectStiffness, "isotropic shorthand: kxx = kyy = stiffness", 0.0});
    a->Visit("damping", &damping, {"N s/m", Rule::kNonNegative, "isotropic shorthand: cxx = cyy = damping", 0.0});
    a->Visit("kxx", &kxx, {"N/m", kStiffness, "direct stiffness, x", 0.0});
    a->Visit("kxy", &kxy, {"N/m", kStiffness, "cross-coupled stiffness: f_x = -kxy y", 0.0});
    a->Visit("kyx", &kyx, {"N/m", kStiffness, "cross-coupled stiffness: f_y = -kyx x", 0.0});
    a->Visit("kyy", &kyy, {"N/m", kStiffness, "direct stiffness, y", 0.0});
    a->Visit("cxx", &cxx, {"N s/m", Rule::kAny, "direct damping, x", 0.0});
    a->Visit("cxy", &cxy, {"N s/m", Rule::kAny, "cross-coupled damping: f_x = -cxy y'", 0.0});
    a->Visit("cyx", &cyx, {"N s/m", Rule::kAny, "cross-coupled damping: f_y = -cyx x'", 0.0});
    a->Visit("cyy", &cyy, {"N s/m", Rule::kAny, "direct damping, y", 0.0});
    a->Visit("table_rows", &table_rows,
             {"", Rule::kNonNegative, "written by the reader from speeds_rpm: rows of this record's table (0: constants)", 0.0});
    a->Visit("speed_rpm", &speed_rpm, {"rpm", Rule::kNonNegative, "written by the reader: this table row's speed", 0.0});
    a->Visit("hold", &hold, {"", Rule::kNonNegative, "written by the reader: 1 = extrapolate: hold", 0.0});
    a->Visit("pedestal_mass", &pedestal_mass,
             {"kg", Rule::kNonNegative, "pedestal mass m_p under the bearing (0 = none; with pedestal_stiffness > 0)", 0.0});
    a->Visit("pedestal_stiffness", &pedestal_stiffness,
             {"N/m", Rule::kNonNegative, "pedestal spring to ground k_p, in series with the bearing", 0.0});
    a->Visit("pedestal_damping", &pedestal_damping, {"N s/m", Rule::kNonNegative, "pedestal damper to ground c_p", 0.0});
  }
};
struct FiniteElementRotor {
  static constexpr std::string_view kWord = "finite_element";
  BeamTheory beam = BeamTheory::kTimoshenko;
  double density = 0;         ///< rho [kg/m^3]
  double youngs_modulus = 0;  ///< E [Pa]
  double shear_modulus = 0;   ///< G [Pa] (from the Poisson ratio when that is given)
  double poisson_ratio = 0;   ///< nu, -1 < nu < 0.5, when given instead of G (read only to derive G)
  std::vector<ShaftSection> sections;
  std::vector<Disk> disks;
  std::vector<Bearing> bearings;
  std::vector<Bearing> seals;  ///< the same records as bearings: annular and labyrinth seals
  int modes = 1;                       ///< n lowest bending modes kept
  std::vector<double> damping_ratio;   ///< modal zeta_i, one per kept mode
  bool gyroscopic = false;             ///< disks' and shaft's gyroscopic moments at the running speed
  double contact_location = 0;         ///< b [m]
  double imbalance_location = 0;       ///< [m]
  /// As UniformBeamRotor's: set by the builder; the mesh has a node at each.
  std::vector<double> more_contact_locations;
  double Length() const;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("modes", &modes, fields::kModes);
    a->VisitPerMode("damping_ratio", &damping_ratio, fields::kDampingRatio);
    a->Visit("contact_location", &contact_location, fields::kContactLocation);
    a->Visit("imbalance_location", &imbalance_location, fields::kImbalanceLocation);
    a->VisitWord("beam", &beam,
                 {"", Rule::kAny, "shaft element: timoshenko (Nelson 1980: shear and rotary inertia) or euler_bernoulli",
                  std::string("timoshenko")});
    a->Visit("material.density", &density, {"kg/m^3", Rule::kPositive, "shaft density rho"});
    a->Visit("material.youngs_modulus", &youngs_modulus, {"Pa", Rule::kPositive, "shaft Young's modulus E"});
    a->Visit("material.shear_modulus", &shear_modulus,
             {"Pa", Rule::kPositive, "shear modulus G (give exactly one of shear_modulus and poisson_ratio)", {}, true,
              "one of two"});
    a->Visit("material.poisson_ratio", &poisson_ratio,
             {"", Rule::Between(-1, false, 0.5, false), "Poisson ratio nu: G = E / (2 (1 + nu))", {}, true, "one of two"});
    a->VisitList("sections", &sections,
                 {"", Rule::kAny, "shaft segments from z = 0, in order: {length, diameter, inner_diameter, elements}"});
    a->VisitList("disks", &disks,
                 {"", Rule::kAny, "rigid disks lumped at a node: {location, mass, polar_inertia, diametral_inertia} or {location, width, outer_diameter, inner_diameter, density}; a mass alone is a point mass",
                  std::vector<double>{}});
    a->VisitList("bearings", &bearings,
                 {"", Rule::kAny,
                  "spring and damper to ground: {location, stiffness, damping} (isotropic) or {location, kxx, kxy, kyx, "
                  "kyy, cxx, cxy, cyx, cyy} (unnamed = 0)"});
    a->Visit("gyroscopic", &gyroscopic,
             {"", Rule::kAny, "true: the disks' and shaft's gyroscopic moments at the running speed", 0.0});
    a->VisitList("seals", &seals,
                 {"", Rule::kAny, "seals, the same records as bearings (not counted as supports)", std::vector<double>{}});
  }
};

/// The rotor's kind: each alternative is one model with its own fields.
using RotorKind = std::variant<JeffcottRotor, UniformBeamRotor, FiniteElementRotor>;

struct Rotor : KindAccess<Rotor> {
  RotorKind kind;
  double radius = 0;         ///< r [m] at the rub, > 0
  double imbalance = 0;      ///< m*a [kg m], >= 0
  double polar_inertia = 0;  ///< [kg m^2], 0 = imposed speed
  double drive_torque = 0;   ///< [N m]
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitKind("type", &kind,
                 {"", Rule::kAny,
                  "rotor model: jeffcott (point mass), uniform_beam (pinned-pinned Euler beam) or finite_element (shaft "
                  "sections, disks, bearings)"});
    a->Visit("radius", &radius, {"m", fields::kRadiusRule, "rotor radius r at the rub"});
    a->Visit("imbalance", &imbalance, {"kg m", Rule::kNonNegative, "imbalance m*a (0 = balanced)", 0.0});
    a->Visit("polar_inertia", &polar_inertia,
             {"kg m^2", Rule::kNonNegative, "polar moment of inertia for a free spin (0 = speed imposed)", 0.0});
    a->Visit("drive_torque", &drive_torque,
             {"N m", Rule::kAny, "constant motor torque driving the spin (with polar_inertia)", 0.0});
  }
};

/// One layer of Bartha's nested stator: a mass and the spring and damper
/// that join it to the next layer outward (the last layer's: to ground).
struct StatorLayer {
  double mass = 0;       ///< [kg], > 0
  double stiffness = 0;  ///< [N/m], > 0
  double damping = 0;    ///< [N s/m], >= 0
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("mass", &mass, {"kg", Rule::kPositive, "layer mass"});
    a->Visit("stiffness", &stiffness, {"N/m", Rule::kPositive, "spring to the next layer (the last: to ground)"});
    a->Visit("damping", &damping, {"N s/m", Rule::kNonNegative, "damper beside that spring", 0.0});
  }
};
/// One mode of a stator reduced to its modes at the contact.
struct StatorMode {
  double frequency_hz = 0;   ///< [Hz], > 0
  double modal_mass = 0;     ///< m_j [kg], > 0
  double damping_ratio = 0;  ///< zeta_j in [0, 1)
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("frequency_hz", &frequency_hz, {"Hz", Rule::kPositive, "natural frequency"});
    a->Visit("modal_mass", &modal_mass, {"kg", Rule::kPositive, "modal mass at the contact"});
    a->Visit("damping_ratio", &damping_ratio,
             {"", Rule::Between(0, true, 1, false), "modal damping ratio (underdamped: < 1)", 0.0});
  }
};

// The stator types (contract section "Stator types"): each type is one model,
// the same in the analytic and the transient analysis. A type is its struct
// here (its word, its fields in Serialize, its own rules in Check), one
// alternative of StatorKind, and its description in stator_description.cc.
// A type whose degrees of freedom are a list of records names it (kDofList).

/// Black's point-mass stator (Eq. 3; mass 0: his massless stator, Eq. 13).
struct PointMassStator {
  static constexpr std::string_view kWord = "point_mass";
  double mass = 0;       ///< m_s [kg], >= 0
  double stiffness = 0;  ///< k_s [N/m], > 0
  double damping = 0;    ///< c_s [N s/m], >= 0
  template <class Archive>
  void Serialize(Archive* a) {
    fields::VisitMassOnMount(a, &mass, &stiffness, &damping);
  }
  KindIssues Check() const { return {}; }
};

/// Yu et al.'s rotor-only model (Eq. 17): a rigid stator, k_s in series with
/// the contact along the normal.
struct RotorOnlyStator {
  static constexpr std::string_view kWord = "rotor_only";
  double stiffness = 0;  ///< k_s [N/m], > 0
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("stiffness", &stiffness, fields::kStatorStiffness);
  }
  KindIssues Check() const { return {}; }
};

/// Bartha's nested stator: layers in series, from the contact outward.
struct NestedStator {
  static constexpr std::string_view kWord = "nested";
  static constexpr std::string_view kDofList = "layers";
  std::vector<StatorLayer> layers;
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitList("layers", &layers,
                 {"", Rule::kAny,
                  "nested stator, from the contact outward: {mass, stiffness, damping}; layer i's spring joins "
                  "layer i + 1, the last layer's goes to ground"});
  }
  KindIssues Check() const;
};

/// A stator reduced to its modes at the contact.
struct ModalStator {
  static constexpr std::string_view kWord = "modal";
  static constexpr std::string_view kDofList = "modes";
  std::vector<StatorMode> modes;
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitList("modes", &modes,
                 {"", Rule::kAny, "modal stator, its modes at the contact: {frequency_hz, modal_mass, damping_ratio}"});
  }
  KindIssues Check() const;
};

/// A seal ring the rotor rubs on: a rigid ring of mass m_s (> 0) held by its
/// compliant mount (k_s, c_s) to the casing, taken as ground.
struct SealStator {
  static constexpr std::string_view kWord = "seal";
  double mass = 0;       ///< ring mass m_s [kg], > 0
  double stiffness = 0;  ///< mount stiffness k_s [N/m], > 0
  double damping = 0;    ///< mount damping c_s [N s/m], >= 0
  template <class Archive>
  void Serialize(Archive* a) {
    fields::VisitMassOnMount(a, &mass, &stiffness, &damping);
  }
  KindIssues Check() const;
};

/// The stator's type: each alternative is one model with its own fields.
using StatorKind = std::variant<PointMassStator, RotorOnlyStator, NestedStator, ModalStator, SealStator>;

struct Stator : KindAccess<Stator> {
  StatorKind kind;
  Stator() = default;
  template <class Kind, class = std::enable_if_t<std::is_constructible_v<StatorKind, Kind>>>
  Stator(Kind k) : kind(std::move(k)) {}  // NOLINT: a stator is any of its kinds
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitKind("type", &kind,
                 {"", Rule::kAny,
                  "stator model: point_mass (Black, Eq. 3), rotor_only (Yu et al., Eq. 17: rigid stator, k_s in series "
                  "with the contact), nested (Bartha's layers in series), modal (modes at the contact) or seal (a seal "
                  "ring of mass m_s on its mount k_s, c_s)",
                  std::string("point_mass")});
  }
};

/// Black's point-mass stator (mass 0: Eq. 13) and Yu et al.'s rotor-only one.
inline Stator MakePointMassStator(double mass, double stiffness, double damping) {
  return PointMassStator{mass, stiffness, damping};
}
inline Stator MakeRotorOnlyStator(double stiffness) { return RotorOnlyStator{stiffness}; }

struct Contact {
  double clearance = 0;  ///< C_r [m], > 0
  double friction = 0;   ///< mu [-], >= 0
  ContactLaw law = ContactLaw::kLinear;
  double stiffness = 0;  ///< k_L [N/m] or k_NL [N/m^m], > 0
  double damping = 0;    ///< c_L [N s/m] or c_NL [N s/m^(m+1)], >= 0
  double exponent = 1.5; ///< Hunt-Crossley m, > 0
  FrictionDirection friction_direction = FrictionDirection::kSlip;
  double slip_velocity = 5e-3;  ///< sgn regularisation velocity [m/s], > 0
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("clearance", &clearance, {"m", Rule::kPositive, "radial clearance C_r"});
    a->Visit("friction", &friction, {"", Rule::kNonNegative, "Coulomb friction factor mu"});
    a->VisitWord("law", &law,
                 {"", Rule::kAny, "normal-force law: linear or hunt_crossley", std::string("linear")});
    a->Visit("stiffness", &stiffness,
             {"N/m or N/m^m", Rule::kPositive, "contact stiffness k_L (linear) or k_NL (hunt_crossley)", 1.0e9});
    a->Visit("damping", &damping,
             {"N s/m or N s/m^(m+1)", Rule::kNonNegative, "contact damping c_L (linear) or c_NL (hunt_crossley)", 0.0});
    a->Visit("exponent", &exponent, {"", Rule::kPositive, "Hunt-Crossley exponent m (used by hunt_crossley only)", 1.5});
    a->VisitWord("friction_direction", &friction_direction,
                 {"", Rule::kAny, "slip: f = mu N sgn(V_t); fixed: Black's constant-direction f = mu N",
                  std::string("slip")});
    a->Visit("slip_velocity", &slip_velocity,
             {"m/s", Rule::kPositive, "regularisation of sgn(V_t): f = mu N tanh(V_t / slip_velocity)", 5.0e-3});
  }
};

/// The stator types a contact after the first may have: the lumped ones
/// (a record holds no list of layers or modes).
enum class LumpedStatorType { kPointMass, kRotorOnly, kSeal };
template <>
struct Words<LumpedStatorType> {
  static constexpr std::array<std::string_view, 3> kList = {"point_mass", "rotor_only", "seal"};
};

/// A contact after the first: the second and later entries of a study's
/// `model.contacts` list (contract section "Several contacts"). The first
/// entry is the one-contact shorthand (rotor.contact_location, rotor.radius,
/// contact.*, stator.*), so that `contacts: [one]` is that case bit for bit.
/// A record of numbers: its words (law, friction_direction, stator type)
/// are held as their index in their word list (RecordField::words), and its
/// stator's fields are flat, `stator.mass` as stator_mass.
struct ContactRecord {
  double location = 0;         ///< b [m] on the rotor
  double radius = 0;           ///< r [m] of the rotor there
  double clearance = 0;        ///< C_r [m]
  double friction = 0;         ///< mu
  double law = 0;              ///< Words<ContactLaw> index
  double stiffness = 1e9;      ///< k_L or k_NL
  double damping = 0;          ///< c_L or c_NL
  double exponent = 1.5;       ///< Hunt-Crossley m
  double friction_direction = 0;  ///< Words<FrictionDirection> index
  double slip_velocity = 5e-3;    ///< [m/s]
  double stator_type = 0;         ///< Words<LumpedStatorType> index
  double stator_mass = 0, stator_stiffness = 0, stator_damping = 0;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("location", &location, {"m", Rule::kNonNegative, "contact location b on the rotor"});
    a->Visit("radius", &radius, {"m", fields::kRadiusRule, "rotor radius r at this contact"});
    a->Visit("clearance", &clearance, {"m", Rule::kPositive, "radial clearance C_r"});
    a->Visit("friction", &friction, {"", Rule::kNonNegative, "Coulomb friction factor mu"});
    a->VisitWordIndex("law", &law, Words<ContactLaw>::kList,
                      {"", Rule::kNonNegative, "normal-force law: linear or hunt_crossley", 0.0});
    a->Visit("stiffness", &stiffness,
             {"N/m or N/m^m", Rule::kPositive, "contact stiffness k_L (linear) or k_NL (hunt_crossley)", 1.0e9});
    a->Visit("damping", &damping,
             {"N s/m or N s/m^(m+1)", Rule::kNonNegative, "contact damping c_L or c_NL", 0.0});
    a->Visit("exponent", &exponent, {"", Rule::kPositive, "Hunt-Crossley exponent m", 1.5});
    a->VisitWordIndex("friction_direction", &friction_direction, Words<FrictionDirection>::kList,
                      {"", Rule::kNonNegative, "slip (f = mu N sgn V_t) or fixed (Black's f = mu N)", 0.0});
    a->Visit("slip_velocity", &slip_velocity, {"m/s", Rule::kPositive, "regularisation of sgn(V_t)", 5.0e-3});
    a->VisitWordIndex("stator_type", &stator_type, Words<LumpedStatorType>::kList,
                      {"", Rule::kNonNegative, "stator.type: point_mass, rotor_only or seal", 0.0});
    a->Visit("stator_mass", &stator_mass, {"kg", Rule::kNonNegative, "stator.mass m_s", 0.0});
    a->Visit("stator_stiffness", &stator_stiffness, {"N/m", Rule::kPositive, "stator.stiffness k_s"});
    a->Visit("stator_damping", &stator_damping, {"N s/m", Rule::kNonNegative, "stator.damping c_s", 0.0});
  }
};

struct Model {
  Rotor rotor;
  Stator stator;
  Contact contact;
  std::vector<ContactRecord> more_contacts;  ///< contacts 2, 3, ... (empty: one contact)
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitStruct("rotor", &rotor);
    a->VisitStruct("stator", &stator);
    a->VisitStruct("contact", &contact);
    a->VisitList("more_contacts", &more_contacts,
                 {"", Rule::kAny,
                  "written by the reader from model.contacts: the contacts after the first (the first is the "
                  "shorthand rotor.contact_location, rotor.radius, contact, stator)",
                  std::vector<double>{}});
  }
};

/// One contact of a model, typed: where it is, the rotor's radius there, its
/// contact law and its stator. Contact 1 is the shorthand's.
struct ContactSite {
  double location = 0;  ///< b [m] (a Jeffcott rotor: 0, its one point)
  double radius = 0;    ///< r [m]
  Contact contact;
  Stator stator;
};
/// Every contact of a model, the first (the shorthand) first.
std::vector<ContactSite> ContactSites(const Model& model);
/// The typed contact of one record.
ContactSite SiteOf(const ContactRecord& record);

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
