// The schema table: defaults are MODEL.md's numbers (written here from
// MODEL.md and SCHEMA.md, not read from the table), cases/README.md carries
// exactly the generated key tables, and the value formatting round-trips.
#include "cases/config/case_loader.hpp"
#include "cases/config/key_docs.hpp"
#include "cases/config/schema.hpp"

#include "mesh/params.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace {

// Checks every default against MODEL.md section 2 / SCHEMA.md.
void expect_model_defaults(const rw::CaseConfig& c) {
  EXPECT_EQ(c.case_info.name, "unnamed");
  EXPECT_EQ(c.vehicle.load_mass_kg, 7000.0);
  EXPECT_EQ(c.vehicle.gravity_m_per_s2, 9.81);
  EXPECT_EQ(c.vehicle.suspension_stiffness_N_per_m, 1.176e6);
  EXPECT_EQ(c.vehicle.suspension_damping_Ns_per_m, 10.0e3);
  EXPECT_EQ(c.vehicle.axle_mass_kg, 0.0);
  EXPECT_EQ(c.vehicle.preset, rw::VehiclePreset::kNone);
  EXPECT_EQ(rw::kCrh380aUnsprungMassKg, 1850.0 / 2);
  EXPECT_EQ(c.wheel.profile.name, "S1002");  // MODEL.md's LMA was not found in public sources (mesh/README.md)
  EXPECT_EQ(c.wheel.rolling_radius_m, 0.86 / 2);
  EXPECT_EQ(c.wheel.rolling_circle_from_back_m, 0.070);
  EXPECT_EQ(c.rail.profile.name, "CN60");
  EXPECT_EQ(c.rail.inclination_denominator, 40.0);
  EXPECT_EQ(c.weld.shape, rw::WeldShape::kStandard);
  EXPECT_EQ(c.weld.long_wavelength_m, 1.0);
  EXPECT_EQ(c.weld.long_wave_depth_mm, 0.0);
  EXPECT_EQ(c.weld.short_wavelength_m, 0.1);
  EXPECT_EQ(c.weld.short_wave_depth_mm, 0.2);
  EXPECT_EQ(c.weld.band_width_m, 0.03);
  EXPECT_EQ(c.weld.yield_ratio, 0.85);
  EXPECT_EQ(c.fasteners.spacing_m, 0.65);
  EXPECT_EQ(c.fasteners.stiffness_N_per_m, 50.0e6);
  EXPECT_EQ(c.fasteners.damping_Ns_per_m, 70.0e3);
  EXPECT_EQ(c.fasteners.weld_offset_m, 0.65 / 2);  // the weld at mid-span
  EXPECT_EQ(c.slab.E_Pa, 35.0e9);
  EXPECT_EQ(c.slab.poisson, 0.2);
  EXPECT_EQ(c.slab.density_kg_per_m3, 2500.0);
  EXPECT_EQ(c.slab.thickness_m, 0.2);
  EXPECT_EQ(c.slab.width_m, 2.55 / 2);
  EXPECT_EQ(c.slab.bottom, rw::SlabBottom::kFixed);
  for (const rw::SteelConfig* s : {&c.materials.rail, &c.materials.wheel}) {
    EXPECT_EQ(s->E_Pa, 206.0e9);
    EXPECT_EQ(s->poisson, 0.3);
    EXPECT_EQ(s->density_kg_per_m3, 7850.0);
    EXPECT_EQ(s->yield_Pa, 0.8e9);
    EXPECT_EQ(s->hardening, rw::HardeningLaw::kBilinear);
  }
  EXPECT_EQ(c.contact.friction, 0.3);
  EXPECT_EQ(c.run.mode, rw::RunMode::kRolling);
  EXPECT_EQ(c.run.speed_kmh, 330.0);
  EXPECT_EQ(c.run.start_x_m, -0.5);
  EXPECT_EQ(c.run.end_x_m, 1.2);
  EXPECT_EQ(c.run.drive, rw::Drive::kPrescribed);
  EXPECT_EQ(c.mesh.preset, rw::MeshPreset::kCoarse);
  EXPECT_EQ(c.mesh.contact_size_m, rw::mesh::mesh_preset("coarse").contact_size_m);
  EXPECT_EQ(c.output.fields, true);
  EXPECT_EQ(c.output.images, true);
}

TEST(Schema, DefaultConstructedCaseHasModelValues) { expect_model_defaults(rw::CaseConfig{}); }

TEST(Schema, EmptyCaseFileLoadsToModelValues) {
  const rw::CaseLoad load = rw::load_case_text("", "empty.toml", "");
  ASSERT_TRUE(load.ok()) << load.errors.front();
  expect_model_defaults(load.config);
  EXPECT_TRUE(load.stated_keys.empty());
}

TEST(Schema, PresetSizesAreTheMeshGeneratorsPresets) {
  for (const auto p : {rw::MeshPreset::kCoarse, rw::MeshPreset::kMedium, rw::MeshPreset::kPaper}) {
    const rw::mesh::MeshControls m = rw::mesh::mesh_preset(rw::mesh_preset_name(p));
    EXPECT_EQ(rw::mesh_preset_sizes(p).contact_size_m, m.contact_size_m) << m.preset;
    EXPECT_EQ(rw::mesh_preset_sizes(p).coarse_size_m, m.coarse_size_m) << m.preset;
  }
  EXPECT_EQ(rw::mesh_preset_sizes(rw::MeshPreset::kPaper).contact_size_m, 1.5e-3);  // MODEL.md: the study's size
}

TEST(Schema, KeysAreUniqueDocumentedAndComplete) {
  std::set<std::string> names;
  for (const rw::KeySpec& k : rw::case_schema()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name;
    EXPECT_TRUE(k.get && k.set) << k.name;
    EXPECT_EQ(rw::find_case_key(k.name), &k);
    // The default passes its own key's check.
    rw::KeyValue v = k.get(rw::CaseConfig{});
    EXPECT_EQ(rw::check_value(k, v), "") << k.name;
  }
  // Every key of the draft schema (SCHEMA.md) is there, plus run.mode.
  for (const char* key :
       {"case.name", "vehicle.load_mass_kg", "vehicle.preset", "wheel.hub_width_m", "rail.absorbing_ends",
        "weld.profile_csv", "weld.decay_depth_m", "fasteners.pad_height_m", "slab.foundation_stiffness_Pa_per_m",
        "materials.rail.hardening_table", "materials.wheel.tangent_modulus_Pa", "contact.penalty_factor",
        "run.mode", "run.max_energy_error", "mesh.fine_zone_end_m", "output.image_height_px"})
    EXPECT_NE(rw::find_case_key(key), nullptr) << key;
  EXPECT_EQ(rw::case_schema().size(), 105u) << "a key was added or removed: update this count and the report";
}

TEST(Schema, ReadmeKeyTablesAreTheGeneratedOnes) {
  std::ifstream in(std::string(RAILWELD_SOURCE_DIR) + "/cases/README.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const auto begin = readme.find(rw::kKeysBegin);
  const auto end = readme.find(rw::kKeysEnd);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  std::istringstream in_readme(readme.substr(begin, end + rw::kKeysEnd.size() + 1 - begin));
  std::istringstream in_table(rw::schema_markdown());
  for (int line = 1;; ++line) {
    std::string a, b;
    const bool more_readme = static_cast<bool>(std::getline(in_readme, a));
    const bool more_table = static_cast<bool>(std::getline(in_table, b));
    if (!more_readme && !more_table) break;
    ASSERT_EQ(a, b) << "cases/README.md is out of date (line " << line << " of its keys section): replace the section "
                    << "with the output of `railweld keys --markdown`";
  }
}

TEST(Schema, ShortestNumberReadsBackExactly) {
  for (double v : {0.1, 0.22, 330.0, 1.176e6, 206e9, 1e-3, 4e-3, -0.5, 0.325, 1.0 / 3.0, 7850.0, 5e-324}) {
    const std::string s = rw::shortest_number(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(rw::shortest_number(0.1), "0.1");
  EXPECT_EQ(rw::shortest_number(7000.0), "7000");
  EXPECT_EQ(rw::shortest_number(1.176e6), "1.176e6");
  EXPECT_EQ(rw::shortest_number(-0.0), "0");
  EXPECT_EQ(rw::format_value(rw::KeyValue(330.0), rw::ValueStyle::kToml), "330.0");
  EXPECT_EQ(rw::format_value(rw::KeyValue(std::string("a\"b")), rw::ValueStyle::kJson), "\"a\\\"b\"");
}

TEST(Schema, ChoicesAreCanonicalisedAndExpectedTextNamesThem) {
  const rw::KeySpec& shape = *rw::find_case_key("weld.shape");
  rw::KeyValue v = std::string("CSV");
  EXPECT_EQ(rw::check_value(shape, v), "");
  EXPECT_EQ(std::get<std::string>(v), "csv");
  EXPECT_EQ(rw::expected_text(shape), "one of \"standard\", \"csv\" or \"none\"");
  EXPECT_EQ(rw::expected_text(*rw::find_case_key("run.speed_kmh")), "a number in (0, 600] [km/h]");
  EXPECT_EQ(rw::expected_text(*rw::find_case_key("vehicle.suspension_stiffness_N_per_m")), "a number > 0 [N/m]");
}

}  // namespace
