// The files of a run folder (`railweld run CASE.toml --out DIR`) that the
// pictures read, and the names inside them: the one contract between the run
// driver that writes them and cases/pictures/ that draws them.
//
//   DIR/case.toml        the resolved case (rw::case_to_toml), loads back with rw::load_case
//   DIR/history.csv      one header row of column names (units as suffixes), then one row
//                        per output step; the columns below are looked up by name
//   DIR/summary.json     the run's figures; the force peaks below are read by path
//   DIR/fields.pvd       <DataSet timestep="t [s]" file="fields/NAME.vtu"/> per field output
//   DIR/fields/*.vtu     cases/output/vtu_writer.hpp: Points = the REFERENCE configuration
//                        (the same in every file), point array displacement = current -
//                        reference [m], so the current shape is Points + displacement
//   DIR/images/          written by cases/pictures/ (run_pictures.hpp)
#pragma once

namespace rw::pictures {

inline constexpr const char* kCaseFile = "case.toml";
inline constexpr const char* kHistoryFile = "history.csv";
inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kFieldsIndex = "fields.pvd";
inline constexpr const char* kImagesDir = "images";

// Point arrays of the field VTUs.
inline constexpr const char* kDisplacementArray = "displacement";      // [3n] m
inline constexpr const char* kVelocityArray = "velocity";              // [3n] m/s
inline constexpr const char* kContactPressureArray = "contact_pressure";  // [n] Pa, >= 0
// Cell arrays.
inline constexpr const char* kVonMisesArray = "von_mises";             // [e] Pa (one-point stress)
inline constexpr const char* kPlasticStrainArray = "plastic_strain";   // [e] equivalent plastic strain
inline constexpr const char* kPartArray = "part";                      // [e] Int32: rail 0, wheel 1, slab 2, weld 3
inline constexpr const char* kMaterialArray = "material";              // [e] Int32

// Part ids (mesh/track_model_mesh.hpp rw::mesh::Part).
inline constexpr int kPartRail = 0, kPartWheel = 1, kPartSlab = 2, kPartWeld = 3;

// history.csv columns.
inline constexpr const char* kHistoryTime = "t_s";
inline constexpr const char* kHistoryPosition = "x_m";          // wheel position from the weld centre
inline constexpr const char* kHistoryVerticalForce = "Fz_N";    // vertical contact force, + in compression

// summary.json: the force peaks marked on the force plot, as dotted paths to
// numbers (null when the window was empty: no marker).
struct SummaryPeakPaths {
  const char* label;
  const char* force_kN;
  const char* x_m;
};
inline constexpr SummaryPeakPaths kSummaryPeaks[] = {
    {"P1", "P1_kN", "P1_x_m"},
    {"P2", "P2_kN", "P2_x_m"},
    {"min", "force.min_kN", "force.min_x_m"},
};
inline constexpr const char* kSummaryStaticLoad = "static_wheel_load_kN";

}  // namespace rw::pictures
