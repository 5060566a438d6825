#include "cases/pictures/run_pictures.hpp"

#include "cases/config/schema.hpp"
#include "cases/pictures/force_history_plot.hpp"
#include "cases/pictures/run_folder.hpp"
#include "cases/pictures/run_layout.hpp"
#include "render/animation.hpp"
#include "render/gif_writer.hpp"
#include "render/line_plot.hpp"
#include "render/png_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace rw::pictures {

namespace fs = std::filesystem;

namespace {

struct Instant {
  std::string label;   // "before", "x+0.120"
  std::size_t field;   // index into RunFolder::fields
};

std::string x_label(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "x%+.3f", x);
  return buf;
}

// Reads field outputs and keeps the RunMesh of the last one read (rebuilt
// only if a file's mesh differs), so every frame of a run is drawn from one
// set of boundary surfaces.
class FrameSource {
 public:
  FrameSource(const RunFolder& run, bool show_slab) : run_(run), show_slab_(show_slab) {}

  void load(std::size_t i) {
    current_ = i;
    try {
      file_ = read_vtu(run_.fields[i].file);
      if (!mesh_ || !mesh_->matches(file_)) mesh_ = std::make_unique<RunMesh>(file_, show_slab_);
    } catch (const VtuError& e) {
      throw RunFolderError(e.what());
    }
  }
  FrameFields prepare(PictureField field, double scale) {
    try {
      return prepare_frame(*mesh_, file_, field, scale);
    } catch (const VtuError& e) {
      throw RunFolderError(run_.fields[current_].file.string() + ": " + e.what());
    }
  }
  const RunMesh& mesh() const { return *mesh_; }

 private:
  const RunFolder& run_;
  bool show_slab_;
  VtuMesh file_;
  std::unique_ptr<RunMesh> mesh_;
  std::size_t current_ = 0;
};

struct Context {
  const RunFolder& run;
  const OutputConfig& out;
  PictureField field;
  fs::path dir;
  SurfaceRenderer renderer;
  Font font = Font::load_default();
  FrameSource source;
  PicturesResult result;

  Context(const RunFolder& r, PictureField f, fs::path d)
      : run(r), out(r.config.output), field(f), dir(std::move(d)), source(r, r.config.output.show_slab) {}

  std::string field_name() const { return field_spec(field).name; }

  FrameFields frame(std::size_t i) {
    source.load(i);
    return source.prepare(field, out.deformation_scale);
  }

  PictureSpec spec(View v, std::size_t i, std::optional<double> scale_max) const {
    const CaseConfig& c = run.config;
    PictureSpec s;
    s.view = v;
    s.field = field;
    s.width = out.image_width_px;
    s.height = out.image_height_px;
    s.bands = out.contour_bands;
    s.scale_max = scale_max;
    s.closeup_radius_m = out.closeup_radius_m;
    s.custom = {out.camera_azimuth_deg, out.camera_elevation_deg, out.camera_distance_m, out.camera_fov_deg};
    s.deformation_scale = out.deformation_scale;
    s.title.case_name = c.case_info.name;
    if (c.run.mode == RunMode::kRolling) s.title.speed_kmh = c.run.speed_kmh;
    s.title.weld_depth_mm = case_weld_depth_mm(c);
    s.title.position_m = run.fields[i].x_m;
    s.title.time_s = run.fields[i].time_s;
    return s;
  }

  void write(const fs::path& file, const Image& image) {
    write_png(file.string(), image);
    result.files.push_back(file);
  }
};

// The top of the colour scale: output.contour_max, or the largest drawn value over every field output.
double scale_top(Context& cx) {
  if (cx.out.contour_max > 0) return cx.out.contour_max;
  double top = 0;
  for (std::size_t i = 0; i < cx.run.fields.size(); ++i) {
    const FrameFields f = cx.frame(i);  // loads the mesh first
    top = std::max(top, selection_max(cx.source.mesh().drawn, f));
  }
  return top;
}

std::vector<Instant> instants(const RunFolder& run, const PictureRequest& req, std::vector<std::string>& notes) {
  const auto& f = run.fields;
  const double lo = f.front().x_m, hi = f.back().x_m;
  if (req.at_x_m) {
    const std::optional<std::size_t> i = nearest_field(f, *req.at_x_m);
    if (!i)
      throw RunFolderError("--at x=" + shortest_number(*req.at_x_m) + ": outside the saved field outputs, x in [" +
                           shortest_number(lo) + ", " + shortest_number(hi) + "] m");
    return {{x_label(*req.at_x_m), *i}};
  }
  if (run.config.run.mode == RunMode::kStatic) return {{"static", f.size() - 1}};
  std::vector<Instant> out;
  const OutputConfig& o = run.config.output;
  const std::pair<const char*, double> wanted[] = {
      {"before", o.image_before_x_m}, {"weld", o.image_weld_x_m}, {"after", o.image_after_x_m}};
  for (const auto& [label, x] : wanted) {
    if (const std::optional<std::size_t> i = nearest_field(f, x)) {
      out.push_back({label, *i});
    } else {
      notes.push_back(std::string("output.image_") + label + "_x_m = " + shortest_number(x) +
                      " m is outside the saved field outputs (x in [" + shortest_number(lo) + ", " +
                      shortest_number(hi) + "] m): no \"" + label + "\" pictures");
    }
  }
  return out;
}

View animation_view(AnimationView v) {
  switch (v) {
    case AnimationView::kOverview: return View::kOverview;
    case AnimationView::kSection: return View::kSection;
    case AnimationView::kCustom: return View::kCustom;
    case AnimationView::kContact: break;
  }
  return View::kContact;
}

void write_animation(Context& cx, View view, double top) {
  const std::string name = std::string(field_spec(cx.field).name) + "_" + view_name(view);
  AnimationOptions opt;
  opt.directory = (cx.dir / "animation").string();
  opt.name = name;
  opt.fps = cx.out.animation_fps;
  opt.gif_palette = make_gif_palette(picture_color_map(cx.out.contour_bands, top), Scene{}.lighting);
  AnimationWriter writer(opt);
  for (std::size_t i = 0; i < cx.run.fields.size(); ++i) {
    const FrameFields f = cx.frame(i);  // before mesh(): it loads the file
    writer.add_frame(render_picture(cx.renderer, cx.font, cx.source.mesh(), f, cx.spec(view, i, top)));
  }
  const AnimationResult r = writer.finish();
  for (const std::string& file : r.files) cx.result.files.emplace_back(file);
  if (!r.note.empty()) cx.result.notes.push_back(r.note);
}

void write_force_plot(Context& cx) {
  if (cx.run.history.x_m.size() < 2) {
    cx.result.notes.push_back("history.csv has one row: no force plot");
    return;
  }
  cx.write(cx.dir / "force.png", render_line_plot(run_force_plot(cx.run), cx.font, cx.out.image_width_px,
                                                  cx.out.image_height_px));
}

}  // namespace

std::vector<std::string> request_view_names() {
  std::vector<std::string> names;
  for (View v : all_views()) names.emplace_back(view_name(v));
  names.emplace_back("animation");
  names.emplace_back("force");
  return names;
}

std::vector<std::string> field_names() {
  std::vector<std::string> names;
  for (const FieldSpec& f : field_specs()) names.emplace_back(f.name);
  return names;
}

std::optional<PictureRequest> request_for_view(const std::string& name) {
  PictureRequest r;
  if (name == "animation") {
    r.product = Product::kAnimation;
    return r;
  }
  if (name == "force") {
    r.product = Product::kForce;
    return r;
  }
  for (View v : all_views())
    if (name == view_name(v)) {
      r.product = Product::kView;
      r.view = v;
      return r;
    }
  return std::nullopt;
}

std::optional<PictureField> field_from_name(const std::string& name) {
  for (const FieldSpec& f : field_specs())
    if (name == f.name) return f.kind;
  return std::nullopt;
}

PicturesResult write_run_pictures(const fs::path& run_dir, const std::optional<CaseConfig>& config,
                                  const PictureRequest& req, const fs::path& images_dir) {
  const RunFolder run = open_run_folder(run_dir, config);
  const bool rolling = run.config.run.mode == RunMode::kRolling;
  std::vector<std::string> notes;
  const bool no_fields = run.fields.empty();
  if (no_fields && req.product && req.product != Product::kForce)
    throw RunFolderError(run_dir.string() + ": no field outputs (output.fields = false): only the force plot can be drawn");
  if (no_fields) notes.push_back("output.fields = false: no field outputs, only the force plot");
  const std::vector<Instant> at = no_fields ? std::vector<Instant>{} : instants(run, req, notes);

  const fs::path dir = images_dir.empty() ? run_dir / kImagesDir : images_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RunFolderError(dir.string() + ": cannot create the images folder (" + ec.message() + ")");
  Context cx(run, req.field.value_or(run.config.output.field), dir);
  cx.result.notes = std::move(notes);

  const bool all = !req.product && !no_fields;
  const bool stills = all || req.product == Product::kView;
  const bool animation = (all && rolling && run.config.output.animation && run.fields.size() > 1) ||
                         req.product == Product::kAnimation;
  const bool force = !req.product || req.product == Product::kForce;
  std::vector<View> views;
  if (all) views = {View::kOverview, View::kContact, View::kSection};
  else if (req.product == Product::kView && req.view != View::kWeld) views = {req.view};
  // The weld view: at the last field output (after the pass) unless a position is asked for.
  const bool weld = (all && rolling) || (req.product == Product::kView && req.view == View::kWeld);

  if ((stills && (!views.empty() || weld)) || animation) {
    cx.source.load(0);
    const double top = scale_top(cx);
    for (const Instant& in : at) {
      if (views.empty()) break;
      const FrameFields f = cx.frame(in.field);
      for (View v : views)
        cx.write(dir / (cx.field_name() + "_" + view_name(v) + "_" + in.label + ".png"),
                 render_picture(cx.renderer, cx.font, cx.source.mesh(), f, cx.spec(v, in.field, top)));
    }
    if (weld) {
      const Instant last = req.at_x_m ? at.front() : Instant{"after", run.fields.size() - 1};
      const FrameFields f = cx.frame(last.field);
      PictureSpec s = cx.spec(View::kWeld, last.field, std::nullopt);
      if (!req.at_x_m) s.title.subtitle = "after the pass";
      cx.write(dir / (cx.field_name() + "_weld_" + last.label + ".png"),
               render_picture(cx.renderer, cx.font, cx.source.mesh(), f, s));
    }
    if (animation) write_animation(cx, animation_view(run.config.output.animation_view), top);
  }
  if (force) write_force_plot(cx);
  return std::move(cx.result);
}

}  // namespace rw::pictures
