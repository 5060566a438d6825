// CaseConfig: every setting of one simulation case, one plain struct per
// section of the case file ([vehicle], [wheel], ... see cases/README.md).
// Owning value type. A default-constructed CaseConfig is the default case:
// the initialisers below are MODEL.md's values and the single source of the
// defaults (the schema table reads them from here). Units are SI unless the
// field name says otherwise (speed_kmh, depth_mm); x is along the track with
// the weld centre at x = 0, z is up.
// A CaseConfig from load_case() is "resolved": preset-derived values filled in,
// file paths absolute, CSV contents read and checked.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rw {

struct CaseInfo {
  std::string name = "unnamed";  // shown in titles and the run summary
  std::string description;
};

enum class VehiclePreset { kNone, kCrh380a };

// crh380a: the unsprung mass carried by one wheel is half a 1850 kg wheelset;
// the assembly sets the lumped axle mass to this minus the meshed wheel's mass.
inline constexpr double kCrh380aUnsprungMassKg = 925.0;

struct VehicleConfig {
  double load_mass_kg = 7000.0;                   // sprung point mass above the primary suspension
  double gravity_m_per_s2 = 9.81;
  double suspension_stiffness_N_per_m = 1.176e6;  // primary suspension spring
  double suspension_damping_Ns_per_m = 1.0e4;     // primary suspension dashpot
  double axle_mass_kg = 0.0;                      // extra unsprung mass on the hub reference node
  VehiclePreset preset = VehiclePreset::kNone;
};

struct ProfilePoint {
  double y_m = 0.0;  // lateral, positive toward the track centre
  double z_m = 0.0;  // vertical, up
};

// A cross-section profile: a built-in one by name, or (y, z) points read from a CSV.
struct ProfileSource {
  std::string name;                  // built-in name ("S1002", "CN60"); empty when read from csv_path
  std::string csv_path;              // absolute path of the CSV; empty for a built-in profile
  std::vector<ProfilePoint> points;  // the CSV's points in file order; empty for a built-in profile
};

struct WheelConfig {
  ProfileSource profile{"S1002", {}, {}};  // LMA (TB/T 449) was not found in public sources
  double rolling_radius_m = 0.43;
  double rolling_circle_from_back_m = 0.070;  // lateral distance of the rolling circle from the back face
  double hub_bore_radius_m = 0.10;            // the bore moves rigidly with the axle reference node
  double web_thickness_m = 0.03;              // plate web between rim and hub
  double rim_thickness_m = 0.065;             // radial depth of the rim under the tread at the rolling circle
  double hub_width_m = 0.18;
};

struct RailConfig {
  ProfileSource profile{"CN60", {}, {}};
  double inclination_denominator = 40.0;  // 1:40 cant toward the track centre; 0 = upright
  double length_m = 6.0;                  // the rail spans x in [-length_m/2, +length_m/2]
  bool absorbing_ends = true;             // viscous dashpots (rho c A) at the rail and slab ends
};

enum class WeldShape { kStandard, kCsv, kNone };

struct WeldPoint {
  double x_m = 0.0;   // along the track from the weld centre
  double z_mm = 0.0;  // running-surface offset, positive = weld stands proud
};

struct WeldConfig {
  WeldShape shape = WeldShape::kStandard;  // standard: MODEL.md section 3
  double long_wavelength_m = 1.0;          // L
  double long_wave_depth_mm = 0.0;         // delta1, bump positive
  double short_wavelength_m = 0.1;         // lambda < L
  double short_wave_depth_mm = 0.2;        // delta2, bump positive
  std::string profile_csv;                 // shape csv: absolute path of the (x_m, z_mm) file
  std::vector<WeldPoint> profile_points;   // shape csv: its points, x strictly increasing
  double band_width_m = 0.03;              // weld-metal band centred on x = 0
  double decay_depth_m = 0.004;            // depth below the running surface over which the offset fades
  double yield_ratio = 0.85;               // weld-metal yield / parent rail yield
};

struct FastenerConfig {
  double spacing_m = 0.65;
  double stiffness_N_per_m = 50.0e6;          // per fastener, vertical
  double damping_Ns_per_m = 70.0e3;           // per fastener, vertical
  double lateral_stiffness_N_per_m = 30.0e6;  // per fastener
  double weld_offset_m = 0.325;               // weld x from the nearest fastener (0.325 = mid-span)
  double pad_length_m = 0.18;                 // rail-pad length along x; the spring is spread over it
  double pad_height_m = 0.03;                 // rail foot to slab top: pad + baseplate
};

enum class SlabBottom { kFixed, kFoundation };

struct SlabConfig {
  double thickness_m = 0.2;   // CRTS II
  double width_m = 1.275;     // half of a 2.55 m slab (one rail)
  double E_Pa = 35.0e9;
  double poisson = 0.2;
  double density_kg_per_m3 = 2500.0;
  SlabBottom bottom = SlabBottom::kFixed;
  double foundation_stiffness_Pa_per_m = 0.0;  // bottom foundation: Winkler modulus [Pa/m]
};

enum class HardeningLaw { kBilinear, kTable, kNone };

struct FlowPoint {
  double plastic_strain = 0.0;  // equivalent plastic strain [-]
  double flow_stress_Pa = 0.0;
};

// Elastic-plastic steel (J2, isotropic hardening).
struct SteelConfig {
  double E_Pa = 206.0e9;
  double poisson = 0.3;
  double density_kg_per_m3 = 7850.0;
  double yield_Pa = 0.8e9;
  HardeningLaw hardening = HardeningLaw::kBilinear;  // none: elastic-perfectly plastic
  double tangent_modulus_Pa = 21.0e9;          // bilinear: slope of stress vs total strain after yield
  std::vector<FlowPoint> hardening_table;      // table: starts at (0, yield_Pa), strain increasing
};

struct MaterialsConfig {
  SteelConfig rail;   // parent rail; the weld metal is this with yield x weld.yield_ratio
  SteelConfig wheel;
};

struct ContactConfig {
  double friction = 0.3;        // Coulomb mu
  double penalty_factor = 0.1;  // scales the penalty stiffness estimated from the elements
};

enum class RunMode { kRolling, kStatic };  // static: the wheel rests at start_x_m, no rolling
enum class Drive { kPrescribed, kFree };

struct RunConfig {
  RunMode mode = RunMode::kRolling;
  double speed_kmh = 330.0;
  double start_x_m = -0.5;  // wheel contact x at the start of rolling (static: where the wheel rests)
  double end_x_m = 1.2;
  Drive drive = Drive::kPrescribed;  // prescribed: hub pushed along x at the speed; free: given the speed
  double history_interval_m = 0.001;  // distance rolled between history rows
  double field_interval_m = 0.05;     // distance rolled between field (VTU) outputs
  double time_step_safety = 0.9;      // fraction of the critical time step
  double settle_tolerance = 1.0e-3;   // static settling: residual force / static wheel load
  double max_energy_error = 0.05;     // stop when the energy residual exceeds this fraction
  std::int64_t checkpoint_every_steps = 10000;  // 0: not by steps (cases/checkpoint/README.md)
  double checkpoint_every_minutes = 15.0;       // wall-clock minutes; 0: not by time
};

enum class HourglassType { kStiffness, kViscous };

// Numerical controls of the explicit solver (kernels/README.md) and of the static
// settling (cases/README.md "Settling").
struct SolverConfig {
  HourglassType hourglass_form = HourglassType::kStiffness;
  double hourglass_coefficient = 0.1;   // kappa (Flanagan-Belytschko)
  double bulk_viscosity_linear = 0.06;  // C_l
  double bulk_viscosity_quadratic = 1.5;  // C_q
  double fixed_time_step_s = 0.0;       // > 0: rolling uses this step regardless of stability; 0: automatic
  double settle_time_step_ratio = 10.0; // settling step / rolling step, reached by mass scaling
  int settle_max_steps = 50000;         // settling that has not converged by then stops the run
};

enum class MeshPreset { kCoarse, kMedium, kPaper };

struct MeshPresetSizes {
  double contact_size_m;  // element size in the fine contact zone
  double coarse_size_m;   // largest element size far from the contact zone
};

// The mesh generator's preset sizes (rw::mesh::mesh_preset): one table for both.
MeshPresetSizes mesh_preset_sizes(MeshPreset p);
const char* mesh_preset_name(MeshPreset p);  // "coarse", "medium", "paper"

struct MeshConfig {
  MeshPreset preset = MeshPreset::kCoarse;
  double contact_size_m = mesh_preset_sizes(MeshPreset::kCoarse).contact_size_m;  // from the preset unless stated
  double coarse_size_m = mesh_preset_sizes(MeshPreset::kCoarse).coarse_size_m;    // from the preset unless stated
  double grading_ratio = 1.3;      // max size ratio between neighbouring elements
  double fine_zone_start_m = -0.15;  // x range of the finest rail/wheel zone
  double fine_zone_end_m = 0.45;
};

// What the contour pictures show (cases/pictures/README.md).
enum class PictureField { kVonMises, kPlasticStrain, kContactPressure, kDisplacement };
enum class AnimationView { kOverview, kContact, kSection, kCustom };

struct OutputConfig {
  bool fields = true;   // fields.pvd + fields/*.vtu
  bool images = true;   // the case's pictures in images/
  int image_width_px = 1600;
  int image_height_px = 900;
  double image_before_x_m = -0.1;  // wheel positions of the still pictures: the field output nearest to each
  double image_weld_x_m = 0.0;
  double image_after_x_m = 0.3;
  PictureField field = PictureField::kVonMises;
  double deformation_scale = 1.0;  // drawn deformation = scale x computed (the wheel's rigid motion at 1)
  bool show_slab = false;
  int contour_bands = 12;
  double contour_max = 0.0;        // top of the colour scale in the field's SI unit; 0 = the run's maximum
  double closeup_radius_m = 0.04;  // contact and section views: radius of the region shown
  bool animation = true;
  AnimationView animation_view = AnimationView::kContact;
  double animation_fps = 10.0;
  double camera_azimuth_deg = -70.0;  // the "custom" view: direction from the contact point to the eye
  double camera_elevation_deg = 15.0;
  double camera_distance_m = 0.3;
  double camera_fov_deg = 30.0;
};

// Resource limits checked before a run starts (cases/resources/): 0 = automatic.
struct LimitsConfig {
  double memory_limit_GiB = 0.0;  // 0: the machine's physical memory
  double disk_limit_GiB = 0.0;    // 0: the free space of the output folder's file system
};

struct CaseConfig {
  CaseInfo case_info;  // [case]
  VehicleConfig vehicle;
  WheelConfig wheel;
  RailConfig rail;
  WeldConfig weld;
  FastenerConfig fasteners;
  SlabConfig slab;
  MaterialsConfig materials;
  ContactConfig contact;
  RunConfig run;
  SolverConfig solver;
  MeshConfig mesh;
  OutputConfig output;
  LimitsConfig limits;
};

}  // namespace rw
