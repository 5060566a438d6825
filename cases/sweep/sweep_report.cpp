#include "cases/sweep/sweep_report.hpp"

#include "cases/pictures/run_layout.hpp"
#include "cases/sweep/report_doc.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace rw::sweep {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string opt(const std::optional<double>& v, const char* f = "%.1f") { return v ? fmt(f, *v) : "–"; }

void write_file(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, file);
}

std::string stress_cell(const StressPeak& p) {
  if (!p.MPa) return "–";
  return fmt("%.0f", *p.MPa) + (p.body.empty() ? "" : " " + p.body) + (p.depth_mm ? " @" + fmt("%.1f", *p.depth_mm) + " mm" : "");
}

std::string contact_cell(const RunResult& r) {
  if (!r.contact_lost) return "–";
  if (!*r.contact_lost) return "kept";
  return "lost" + (r.contact_loss_length_m ? " over " + fmt("%.1f", *r.contact_loss_length_m * 1e3) + " mm" : "");
}

void run_table(ReportDoc& doc, const std::vector<RunResult>& runs) {
  std::vector<std::vector<std::string>> rows{{"run", "V [km/h]", "δ2 [mm]", "status", "P1 [kN] (x [m])",
                                              "P2 [kN] (x [m])", "F_max [kN]", "F_min [kN] (x [m])", "contact",
                                              "σvM before / during / after [MPa] (body, depth)", "residual σvM [MPa]",
                                              "weld εp", "wall [s]"}};
  for (const RunResult& r : runs) {
    const auto at = [](const std::optional<double>& f, const std::optional<double>& x) {
      return f ? fmt("%.1f", *f) + (x ? " (" + fmt("%+.3f", *x) + ")" : "") : std::string("–");
    };
    rows.push_back({r.id, fmt("%g", r.speed_kmh), fmt("%g", r.weld_depth_mm), r.status, at(r.P1_kN, r.P1_x_m),
                    at(r.P2_kN, r.P2_x_m), opt(r.max_kN), at(r.min_kN, r.min_x_m), contact_cell(r),
                    stress_cell(r.von_mises[0]) + " / " + stress_cell(r.von_mises[1]) + " / " + stress_cell(r.von_mises[2]),
                    stress_cell(r.residual), opt(r.weld_plastic_strain_max, "%.2g"), opt(r.wall_time_s, "%.0f")});
  }
  doc.table(std::move(rows));
}

void fit_section(ReportDoc& doc, const LawFit& fit) {
  doc.paragraph(law_text(fit) + ".");
  if (!fit.fitted) return;
  static const char* names[4] = {"a [kN]", "b [kN/mm]", "c [kN/(km/h)]", "d [kN/(mm·km/h)]"};
  std::vector<std::vector<std::string>> coef{{"coefficient", "value", "standard error"}};
  for (std::size_t k = 0; k < 4; ++k) coef.push_back({names[k], fmt("%.6g", fit.coef[k]), fmt("%.3g", fit.std_error[k])});
  doc.table(std::move(coef));
  std::vector<std::vector<std::string>> res{{"run", "D [mm]", "V [km/h]", "measured [kN]", "fitted [kN]", "residual [kN]"}};
  for (std::size_t i = 0; i < fit.points.size(); ++i) {
    const FitPoint& p = fit.points[i];
    res.push_back({p.id, fmt("%g", p.depth_mm), fmt("%g", p.speed_kmh), fmt("%.2f", p.force_kN),
                   fmt("%.2f", fit.eval(p.depth_mm, p.speed_kmh)), fmt("%+.2f", fit.residual_kN[i])});
  }
  doc.table(std::move(res));
}

ReportDoc build_report(const SweepConfig& sweep, const SweepResults& r) {
  ReportDoc doc;
  std::size_t complete = 0;
  std::vector<std::string> not_complete;
  for (const RunResult& run : r.runs) {
    if (run.complete())
      ++complete;
    else
      not_complete.push_back(run.id + ": " + run.failure);
  }
  doc.heading("Sweep " + sweep.file.filename().string(), 1);
  doc.paragraph("Base case " + sweep.base_case.string() + "; " + std::to_string(r.runs.size()) + " runs, " +
                std::to_string(complete) + " complete. Force limit " + fmt("%g", sweep.force_limit_kN) +
                " kN; law fitted on the runs at V >= " + fmt("%g", sweep.fit_min_speed_kmh) +
                " km/h. D is the height δ2 of the weld's short-wave bump [mm] (MODEL.md section 3), V the speed [km/h], F_max the largest vertical "
                "wheel/rail force of the run [kN].");
  doc.heading("Grinding recommendation");
  for (const GrindingVerdict& v : r.grinding) {
    doc.paragraph(v.sentence);
    if (!v.evidence.empty()) doc.bullets(v.evidence);
  }
  doc.heading("Runs");
  run_table(doc, r.runs);
  if (!not_complete.empty()) {
    doc.paragraph("Runs without a complete result (left out of the fit, the pictures and the recommendation):");
    doc.bullets(not_complete);
  }
  doc.heading("Fitted law");
  fit_section(doc, r.fmax);
  fit_section(doc, r.p2);
  doc.heading("Contact loss");
  std::vector<std::string> lost;
  for (const RunResult& run : r.runs)
    if (run.complete() && run.contact_lost && *run.contact_lost)
      lost.push_back(run.id + " (V = " + fmt("%g", run.speed_kmh) + " km/h, δ2 = " + fmt("%g", run.weld_depth_mm) +
                     " mm): " + contact_cell(run) +
                     (run.contact_loss_first_x_m ? ", first at x = " + fmt("%+.3f", *run.contact_loss_first_x_m) + " m" : ""));
  if (lost.empty())
    doc.paragraph(complete ? "The wheel keeps contact in every complete run." : "No complete run.");
  else
    doc.bullets(lost);
  doc.heading("Pictures");
  for (const SweepPicture& p : r.pictures.written) doc.image(p.file, p.caption);
  if (!r.pictures.notes.empty()) doc.bullets(r.pictures.notes);
  return doc;
}

}  // namespace

std::vector<FitPoint> fit_points(const std::vector<RunResult>& runs, const std::string& quantity, double min_speed) {
  std::vector<FitPoint> pts;
  for (const RunResult& r : runs) {
    const std::optional<double>& f = quantity == "P2" ? r.P2_kN : r.max_kN;
    if (r.complete() && f && r.speed_kmh >= min_speed) pts.push_back({r.id, r.weld_depth_mm, r.speed_kmh, *f});
  }
  return pts;
}

SweepResults write_sweep_results(const SweepConfig& sweep, const std::vector<PlannedRun>& plan, const fs::path& out_dir,
                                 Font& font) {
  SweepResults r;
  for (const PlannedRun& p : plan)
    r.runs.push_back(read_run_result(p.run.id, p.dir / pictures::kSummaryFile, p.speed_kmh, p.weld_depth_mm));
  r.fmax = fit_law("F_max", fit_points(r.runs, "F_max", sweep.fit_min_speed_kmh));
  r.p2 = fit_law("P2", fit_points(r.runs, "P2", sweep.fit_min_speed_kmh));
  r.grinding = grinding_verdicts(r.runs, sweep.grinding_bands_kmh, sweep.force_limit_kN);
  fs::create_directories(out_dir);
  write_file(out_dir / kSweepCsv, sweep_csv(r.runs));
  write_file(out_dir / kFitJson, fit_json({r.fmax, r.p2}, sweep.fit_min_speed_kmh));
  const fs::path images = out_dir / pictures::kImagesDir;
  r.pictures = write_sweep_pictures(plan, r.runs, r.fmax, sweep.fit_min_speed_kmh, sweep.force_limit_kN, images, font);
  const ReportDoc doc = build_report(sweep, r);
  write_file(out_dir / kReportMd, to_markdown(doc));
  write_file(out_dir / kReportHtml, to_html(doc, "railweld sweep " + sweep.file.filename().string(), images));
  return r;
}

}  // namespace rw::sweep
