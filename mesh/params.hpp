// Parameters of the track model mesh: plain structs, SI units (m), no file or
// solver knowledge. Each field mirrors a key of the case schema (the comment gives
// "[section] key"); fields marked "extra" are not in the schema draft and have
// defaults that the mesh presets set. Measured profiles arrive as point lists
// already read by the caller (metres).
//
// Frame: x along the track (direction of travel), weld centre at x = 0; z up;
// y lateral, positive toward the track centre; y = 0 is the rail axis at the foot.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace rw::mesh {

using Point2 = std::array<double, 2>;

struct RailParams {
  // [rail] profile: name of a rail drawing table (rail_profile_names()): "CN60".
  std::string profile = "CN60";
  // [rail] profile = CSV: measured running surface, points (v, w) [m] in the upright
  // rail frame: v lateral from the rail axis (+ toward the track centre), w height
  // above the foot bottom. It replaces the drawing's crown between the head sides
  // (it must span them); the rest of the section comes from `profile`.
  std::vector<Point2> measured_crown;
  double inclination_denominator = 40.0;  // [rail] 1:N cant toward the track centre; 0 = upright
  double length_m = 6.0;                  // [rail] total length
  double centre_x_m = 0.0;                // extra: x of the rail's mid-length (0: centred on the weld)
};

struct WheelParams {
  // [wheel] profile: name of a tread table (wheel_profile_names()): "S1002", or
  // "measured" with measured_tread.
  std::string profile = "S1002";
  // [wheel] profile = CSV: points (a, dr) [m]: a lateral from the rolling circle,
  // + toward the flange / back face; dr radius minus rolling_radius_m (+ outward).
  // Must span the rim from the front face (a = rolling_circle_from_back - rim_width)
  // to the back face (a = rolling_circle_from_back).
  std::vector<Point2> measured_tread;
  double rolling_radius_m = 0.43;            // [wheel] radius at the rolling circle
  double rolling_circle_from_back_m = 0.070; // [wheel] rolling circle to the back (flange-side) face
  double rim_width_m = 0.135;                // extra: back face to front face
  double rim_thickness_m = 0.065;            // [wheel] radial depth of the rim under the rolling circle
  double web_thickness_m = 0.03;             // [wheel] plate web, centred on the rim
  double hub_bore_radius_m = 0.10;           // [wheel] bore moving rigidly with the axle
  double hub_outer_radius_m = 0.14;          // extra: outer radius of the hub
  double hub_width_m = 0.18;                 // [wheel] hub length along the axle, centred on the rim
};

enum class WeldShapeKind { Standard, Measured, None };

struct WeldParams {
  WeldShapeKind shape = WeldShapeKind::Standard;  // [weld] shape: "standard" | "csv" | "none"
  double long_wavelength_m = 1.0;                 // [weld] L
  double long_wave_depth_m = 0.0;                 // [weld] delta1 (schema in mm), bump positive
  double short_wavelength_m = 0.1;                // [weld] lambda (< L)
  double short_wave_depth_m = 0.2e-3;             // [weld] delta2 (schema in mm)
  std::vector<Point2> measured;                   // [weld] profile_csv read as (x, z) [m]
  double band_width_m = 0.03;                     // [weld] weld-metal band centred on x = 0
  double decay_depth_m = 0.004;                   // [weld] offset fades to 0 over this depth
};

struct FastenerParams {
  double spacing_m = 0.65;      // [fasteners] spacing
  double weld_offset_m = 0.325; // [fasteners] weld x measured from the nearest fastener
  double pad_length_m = 0.18;   // [fasteners] pad length along x; springs spread over it
  double pad_height_m = 0.03;   // [fasteners] gap rail foot -> slab top
};

struct SlabParams {
  double thickness_m = 0.2;               // [slab] thickness
  double width_m = 1.275;                 // [slab] width (half a 2.55 m slab: one rail)
  double track_centre_offset_m = 0.7525;  // extra: rail axis -> track centre = slab inner edge
};

struct RunParams {
  double start_x_m = -0.5;  // [run] contact point x at the start of rolling
  double end_x_m = 1.2;     // [run] contact point x at the end
};

struct MeshControls {
  std::string preset = "coarse";  // [mesh] preset (informational once the sizes are set)
  double contact_size_m = 5e-3;   // [mesh] element size in the fine zone (rail head top, wheel tread)
  double coarse_size_m = 0.1;     // [mesh] largest element size along the rail / wheel circumference
  double grading_ratio = 1.3;     // [mesh] max size ratio between neighbours in graded directions
  double fine_zone_start_m = -0.15;  // [mesh] x range of the finest rail zone (and the wheel arc
  double fine_zone_end_m = 0.45;     //        that rolls over it)
  double path_size_m = 6.25e-3;      // extra: size along the rest of the rolling path (rail x, wheel circumference)
  double section_size_m = 0.025;     // extra: largest size inside the rail and wheel cross-sections
  double slab_size_m = 0.15;         // extra: slab element size
  double fine_band_half_width_m = 0.008;  // extra: lateral half-width of the fine band on rail and wheel
  double fine_depth_m = 5e-3;        // extra: depth below the running surfaces kept at contact size
  // extra: depth below the running surfaces (in the fine band) kept at the finest
  // sweep level: rail x and wheel circumferential sizes <= path size along the path
  double path_depth_m = 10e-3;
  double path_margin_m = 0.05;       // extra: rolling path and fine arcs extended by this at both ends
};

struct TrackModelParams {
  RailParams rail;
  WheelParams wheel;
  WeldParams weld;
  FastenerParams fasteners;
  SlabParams slab;
  RunParams run;
  MeshControls mesh;
};

// Mesh controls of a preset: "coarse" (demo, <= 60k elements), "medium", "paper"
// (1.5 mm contact elements). Throws MeshError for an unknown name.
MeshControls mesh_preset(std::string_view name);

// Largest mesh.path_size_m / mesh.contact_size_m that validate() accepts.
inline constexpr double kMaxPathToContact = 2.0;

// Checks every parameter; throws MeshError naming the first invalid one.
void validate(const TrackModelParams& p);

}  // namespace rw::mesh
