// The pictures of a run folder, written into its images/ folder (or another):
// what `railweld run` draws after a run (output.images = true) and what
// `railweld render RUN_DIR` re-draws from the saved fields.
//
// The full set, for the case's output.field (FIELD) at the wheel positions
// output.image_{before,weld,after}_x_m (INSTANT = before, weld, after; the
// field output nearest to each; a static run has the one instant "static"):
//   FIELD_overview_INSTANT.png, FIELD_contact_INSTANT.png, FIELD_section_INSTANT.png
//   FIELD_weld_after.png                   the weld region at the last field output (rolling runs)
//   animation/FIELD_VIEW_NNNN.png, .gif, .mp4  one frame per field output (output.animation)
//   force.png                              force against position with P1/P2/min and the weld shape
// Without field outputs (the run driver's case has output.fields = false)
// only force.png is drawn, with a note. A request narrows this: one view (or "animation", "force"), another field,
// one wheel position (INSTANT = x+0.123 in metres). Every picture of one call
// uses one colour scale (output.contour_max, or the largest drawn value over
// all field outputs), except the weld view's residual stress (its own scale).
// Same inputs give byte-identical PNG and GIF files.
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/pictures/picture_scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rw::pictures {

enum class Product { kView, kAnimation, kForce };

struct PictureRequest {
  std::optional<Product> product;       // nullopt: the full set
  View view = View::kOverview;          // with product == kView
  std::optional<PictureField> field;    // replaces output.field
  std::optional<double> at_x_m;         // one wheel position instead of the case's instants
};

struct PicturesResult {
  std::vector<std::filesystem::path> files;  // written, in order
  std::vector<std::string> notes;            // instants skipped, MP4 skipped, ...: print them
};

// The request's products. images_dir empty: run_dir/images. `config`: the
// resolved case (the run driver's); nullopt: run_dir/case.toml.
// Throws RunFolderError (missing/incomplete files, x outside the saved
// range, a field the files lack), std::runtime_error for failed writes.
PicturesResult write_run_pictures(const std::filesystem::path& run_dir, const std::optional<CaseConfig>& config,
                                  const PictureRequest& request = {}, const std::filesystem::path& images_dir = {});

// Names for the command line: views and the products "animation", "force".
std::vector<std::string> request_view_names();
std::vector<std::string> field_names();
// Parses a --view / --field value; nullopt for an unknown name.
std::optional<PictureRequest> request_for_view(const std::string& name);
std::optional<PictureField> field_from_name(const std::string& name);

}  // namespace rw::pictures
