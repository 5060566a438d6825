#include "cases/config/schema.hpp"

#include "cases/config/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <type_traits>
#include <utility>

namespace rw {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

NumberRange gt(double v) { return {v, kInf, true, false}; }
NumberRange ge(double v) { return {v, kInf, false, false}; }
NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }
NumberRange open_closed(double lo, double hi) { return {lo, hi, true, false}; }
NumberRange closed_open(double lo, double hi) { return {lo, hi, false, true}; }
NumberRange open_open(double lo, double hi) { return {lo, hi, true, true}; }

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Replaces s by the choice it spells in any case; false when it spells none.
bool canonicalise(const std::vector<std::string>& choices, std::string& s) {
  for (const std::string& c : choices)
    if (lowercase(c) == lowercase(s)) {
      s = c;
      return true;
    }
  return false;
}

bool ends_with_csv(std::string_view s) { return s.size() > 4 && lowercase(s.substr(s.size() - 4)) == ".csv"; }

// An accessor for a (nested) member: member(&CaseConfig::run, &RunConfig::speed_kmh)(c) is c.run.speed_kmh.
template <class... M>
auto member(M... m) {
  return [=](auto& c) -> auto& { return (c .* ... .* m); };
}

KeySpec base(std::string name, KeyKind kind, std::string unit, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.kind = kind;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}

template <class Ref>
KeySpec number(std::string name, Ref ref, std::string unit, NumberRange range, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kNumber, std::move(unit), std::move(doc));
  k.range = range;
  k.get = [ref](const CaseConfig& c) { return KeyValue(ref(c)); };
  k.set = [ref](CaseConfig& c, const KeyValue& v) { ref(c) = std::get<double>(v); };
  return k;
}

template <class Ref>
KeySpec integer(std::string name, Ref ref, std::string unit, NumberRange range, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kInteger, std::move(unit), std::move(doc));
  k.range = range;
  k.get = [ref](const CaseConfig& c) { return KeyValue(std::int64_t{ref(c)}); };
  k.set = [ref](CaseConfig& c, const KeyValue& v) {
    ref(c) = static_cast<std::remove_cvref_t<decltype(ref(c))>>(std::get<std::int64_t>(v));
  };
  return k;
}

template <class Ref>
KeySpec boolean(std::string name, Ref ref, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kBool, "", std::move(doc));
  k.get = [ref](const CaseConfig& c) { return KeyValue(ref(c)); };
  k.set = [ref](CaseConfig& c, const KeyValue& v) { ref(c) = std::get<bool>(v); };
  return k;
}

template <class Ref>
KeySpec text(std::string name, Ref ref, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kString, "", std::move(doc));
  k.get = [ref](const CaseConfig& c) { return KeyValue(ref(c)); };
  k.set = [ref](CaseConfig& c, const KeyValue& v) { ref(c) = std::get<std::string>(v); };
  return k;
}

template <class E, class Ref>
KeySpec choice(std::string name, Ref ref, std::vector<std::pair<std::string, E>> options, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kChoice, "", std::move(doc));
  for (const auto& o : options) k.choices.push_back(o.first);
  k.get = [ref, options](const CaseConfig& c) {
    for (const auto& [label, value] : options)
      if (ref(c) == value) return KeyValue(label);
    return KeyValue(std::string("?"));
  };
  k.set = [ref, options](CaseConfig& c, const KeyValue& v) {
    for (const auto& [label, value] : options)
      if (std::get<std::string>(v) == label) ref(c) = value;
  };
  return k;
}

std::string digest_doubles(const std::vector<double>& values) {
  std::string out;
  char buf[40];
  for (double v : values) {
    std::snprintf(buf, sizeof buf, "%a,", v);  // exact and locale-independent
    out += buf;
  }
  return out;
}

template <class Ref>
KeySpec profile(std::string name, Ref ref, std::vector<std::string> builtins, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kProfile, "(y_m, z_m)", std::move(doc));
  k.choices = std::move(builtins);
  k.get = [ref](const CaseConfig& c) {
    const ProfileSource& p = ref(c);
    return KeyValue(p.name.empty() ? p.csv_path : p.name);
  };
  k.set = [ref, builtins = k.choices](CaseConfig& c, const KeyValue& v) {
    const std::string& s = std::get<std::string>(v);
    const bool builtin = std::find(builtins.begin(), builtins.end(), s) != builtins.end();
    ref(c) = builtin ? ProfileSource{s, {}, {}} : ProfileSource{{}, s, {}};
  };
  k.content_digest = [ref](const CaseConfig& c) {
    const ProfileSource& p = ref(c);
    if (!p.name.empty()) return "builtin:" + p.name;
    std::vector<double> v;
    for (const ProfilePoint& q : p.points) v.insert(v.end(), {q.y_m, q.z_m});
    return "csv:" + digest_doubles(v);
  };
  return k;
}

template <class Ref>
KeySpec hardening_table(std::string name, Ref ref, std::string doc) {
  KeySpec k = base(std::move(name), KeyKind::kPairTable, "[plastic_strain, flow_stress_Pa]", std::move(doc));
  k.get = [ref](const CaseConfig& c) {
    PairTable t;
    for (const FlowPoint& p : ref(c)) t.push_back({p.plastic_strain, p.flow_stress_Pa});
    return KeyValue(t);
  };
  k.set = [ref](CaseConfig& c, const KeyValue& v) {
    std::vector<FlowPoint>& dst = ref(c);
    dst.clear();
    for (const auto& row : std::get<PairTable>(v)) dst.push_back({row[0], row[1]});
  };
  k.extra_check = [](const KeyValue& v) -> std::string {
    for (const auto& row : std::get<PairTable>(v)) {
      if (row[0] < 0) return "a negative plastic strain " + shortest_number(row[0]);
      if (row[1] <= 0) return "a flow stress " + shortest_number(row[1]) + " Pa that is not > 0";
    }
    return "";
  };
  return k;
}

// The text of one key's current value, for the reasons in error messages: weld.shape = "none".
std::string stated(const CaseConfig& c, std::string_view key) {
  const KeySpec* k = find_case_key(key);
  return std::string(key) + " = " + format_value(k->get(c), ValueStyle::kText);
}

std::vector<KeySpec> build_schema() {
  std::vector<KeySpec> t;
  const auto add = [&t](KeySpec k) -> KeySpec& { return t.emplace_back(std::move(k)); };

  // [case]
  add(text("case.name", member(&CaseConfig::case_info, &CaseInfo::name),
           "Name shown in picture titles and the run summary."))
      .hashed = false;
  t.back().extra_check = [](const KeyValue& v) -> std::string {
    return std::get<std::string>(v).empty() ? "an empty name (expected a non-empty string)" : "";
  };
  add(text("case.description", member(&CaseConfig::case_info, &CaseInfo::description),
           "Free text copied into the run summary."))
      .hashed = false;

  // [vehicle]
  add(number("vehicle.load_mass_kg", member(&CaseConfig::vehicle, &VehicleConfig::load_mass_kg), "kg",
             open_closed(0, 50000),
             "Sprung point mass above the primary suspension (the vehicle share carried by one wheel)."));
  add(number("vehicle.gravity_m_per_s2", member(&CaseConfig::vehicle, &VehicleConfig::gravity_m_per_s2), "m/s^2",
             closed(0, 100), "Gravitational acceleration, applied to every mass."));
  add(number("vehicle.suspension_stiffness_N_per_m",
             member(&CaseConfig::vehicle, &VehicleConfig::suspension_stiffness_N_per_m), "N/m", gt(0),
             "Primary suspension spring between the load mass and the axle."));
  add(number("vehicle.suspension_damping_Ns_per_m",
             member(&CaseConfig::vehicle, &VehicleConfig::suspension_damping_Ns_per_m), "N s/m", ge(0),
             "Primary suspension dashpot."));
  add(number("vehicle.axle_mass_kg", member(&CaseConfig::vehicle, &VehicleConfig::axle_mass_kg), "kg",
             closed(0, 5000),
             "Extra unsprung mass lumped on the hub reference node (the axle's share)."));
  t.back().used_when = {{"vehicle.preset", {"none"}}};
  add(choice<VehiclePreset>("vehicle.preset", member(&CaseConfig::vehicle, &VehicleConfig::preset),
                            {{"none", VehiclePreset::kNone}, {"crh380a", VehiclePreset::kCrh380a}},
                            "crh380a: the wheel carries half a 1850 kg wheelset in all (925 kg unsprung); the "
                            "axle mass is then 925 kg minus the meshed wheel's mass."));

  // [wheel]
  add(profile("wheel.profile", member(&CaseConfig::wheel, &WheelConfig::profile), {"S1002"},
              "Tread profile: S1002 (EN 13715), or a CSV of (y_m, z_m) points relative to the case file: y from "
              "the rolling circle, + toward the flange; z the radius minus the rolling radius."));
  t.back().unavailable = {{"LMA", "the LMA tread (TB/T 449) was not found in any public source"}};
  add(number("wheel.rolling_radius_m", member(&CaseConfig::wheel, &WheelConfig::rolling_radius_m), "m",
             open_open(0.2, 0.7), "Nominal rolling radius at the rolling circle."));
  add(number("wheel.rolling_circle_from_back_m",
             member(&CaseConfig::wheel, &WheelConfig::rolling_circle_from_back_m), "m", open_open(0, 0.2),
             "Lateral distance of the rolling circle from the wheel's back face."));
  add(number("wheel.hub_bore_radius_m", member(&CaseConfig::wheel, &WheelConfig::hub_bore_radius_m), "m", gt(0),
             "Radius of the bore that moves rigidly with the axle reference node."));
  add(number("wheel.web_thickness_m", member(&CaseConfig::wheel, &WheelConfig::web_thickness_m), "m", gt(0),
             "Thickness of the plate web between rim and hub (<= hub_width_m)."));
  add(number("wheel.rim_thickness_m", member(&CaseConfig::wheel, &WheelConfig::rim_thickness_m), "m", gt(0),
             "Radial depth of the rim under the tread at the rolling circle (hub_bore_radius_m + "
             "rim_thickness_m < rolling_radius_m)."));
  add(number("wheel.hub_width_m", member(&CaseConfig::wheel, &WheelConfig::hub_width_m), "m", open_closed(0, 0.5),
             "Axial width of the hub."));

  // [rail]
  add(profile("rail.profile", member(&CaseConfig::rail, &RailConfig::profile), {"CN60"},
              "Rail cross-section: CN60, or a CSV of (y_m, z_m) points relative to the case file: the running "
              "surface (crown) across the head, y from the rail axis (+ toward the track centre), z above the "
              "foot, replacing the CN60 crown."));
  t.back().unavailable = {{"UIC60", "no UIC60 (60E1) drawing was found in a public source"}};
  add(number("rail.inclination_denominator", member(&CaseConfig::rail, &RailConfig::inclination_denominator), "",
             ge(0), "Rail cant 1:n toward the track centre; 0 = upright."));
  t.back().extra_check = [](const KeyValue& v) -> std::string {
    const double n = std::get<double>(v);
    return n == 0 || n >= 10 ? "" : "a cant of 1:" + shortest_number(n) + " (expected 0 (upright) or >= 10)";
  };
  t.back().extra_range_text = "0 or >= 10";
  add(number("rail.length_m", member(&CaseConfig::rail, &RailConfig::length_m), "m", open_closed(0, 100),
             "Total rail length; the rail spans x in [-length_m/2, +length_m/2] around the weld."));
  add(boolean("rail.absorbing_ends", member(&CaseConfig::rail, &RailConfig::absorbing_ends),
              "Viscous dashpots (rho c A) at the rail and slab ends, so waves do not reflect back."));

  // [weld]
  add(choice<WeldShape>("weld.shape", member(&CaseConfig::weld, &WeldConfig::shape),
                        {{"standard", WeldShape::kStandard}, {"csv", WeldShape::kCsv}, {"none", WeldShape::kNone}},
                        "Running-surface irregularity: standard = MODEL.md section 3 (long + short cosine wave), "
                        "csv = a measured profile (profile_csv), none = a straight rail (the weld-metal band "
                        "stays)."));
  const KeySpec::Condition standard_only{"weld.shape", {"standard"}};
  add(number("weld.long_wavelength_m", member(&CaseConfig::weld, &WeldConfig::long_wavelength_m), "m", gt(0),
             "L, the long-wave length."))
      .used_when = standard_only;
  add(number("weld.long_wave_depth_mm", member(&CaseConfig::weld, &WeldConfig::long_wave_depth_mm), "mm",
             closed(-5, 5), "delta1, the long-wave depth; positive = bump."))
      .used_when = standard_only;
  add(number("weld.short_wavelength_m", member(&CaseConfig::weld, &WeldConfig::short_wavelength_m), "m", gt(0),
             "lambda, the short-wave length, < long_wavelength_m."))
      .used_when = standard_only;
  add(number("weld.short_wave_depth_mm", member(&CaseConfig::weld, &WeldConfig::short_wave_depth_mm), "mm",
             closed(-5, 5),
             "delta2, the short-wave depth; positive = the weld stands proud."))
      .used_when = standard_only;
  {
    KeySpec& k = add(base("weld.profile_csv", KeyKind::kCsvPath, "(x_m, z_mm)",
                          "File of (x_m, z_mm) points relative to the case file, x strictly "
                          "increasing, z back to 0 at both ends; interpolated smoothly."));
    const auto ref = member(&CaseConfig::weld, &WeldConfig::profile_csv);
    k.get = [ref](const CaseConfig& c) { return KeyValue(ref(c)); };
    k.set = [ref](CaseConfig& c, const KeyValue& v) { ref(c) = std::get<std::string>(v); };
    k.used_when = {{"weld.shape", {"csv"}}};
    k.content_digest = [](const CaseConfig& c) {
      std::vector<double> v;
      for (const WeldPoint& p : c.weld.profile_points) v.insert(v.end(), {p.x_m, p.z_mm});
      return "csv:" + digest_doubles(v);
    };
  }
  add(number("weld.band_width_m", member(&CaseConfig::weld, &WeldConfig::band_width_m), "m", gt(0),
             "Length along x of the weld-metal band centred on x = 0."));
  add(number("weld.decay_depth_m", member(&CaseConfig::weld, &WeldConfig::decay_depth_m), "m", open_closed(0, 0.05),
             "Depth below the running surface over which the irregularity offset fades to 0."))
      .used_when = {{"weld.shape", {"standard", "csv"}}};
  add(number("weld.yield_ratio", member(&CaseConfig::weld, &WeldConfig::yield_ratio), "", open_closed(0, 1.5),
             "Weld-metal yield stress / parent rail yield stress (0.80-0.90 typical)."));

  // [fasteners]
  const auto fast = [](auto m) { return member(&CaseConfig::fasteners, m); };
  add(number("fasteners.spacing_m", fast(&FastenerConfig::spacing_m), "m", open_closed(0, 2),
             "Distance between fasteners along the track."));
  add(number("fasteners.stiffness_N_per_m", fast(&FastenerConfig::stiffness_N_per_m), "N/m", gt(0),
             "Vertical stiffness of one fastener."));
  add(number("fasteners.damping_Ns_per_m", fast(&FastenerConfig::damping_Ns_per_m), "N s/m", ge(0),
             "Vertical damping of one fastener."));
  add(number("fasteners.lateral_stiffness_N_per_m", fast(&FastenerConfig::lateral_stiffness_N_per_m), "N/m", gt(0),
             "Lateral stiffness of one fastener (holds the rail sideways)."));
  add(number("fasteners.weld_offset_m", fast(&FastenerConfig::weld_offset_m), "m", ge(0),
             "x of the weld from the nearest fastener, <= spacing_m/2 (spacing_m/2 = mid-span)."));
  add(number("fasteners.pad_length_m", fast(&FastenerConfig::pad_length_m), "m", gt(0),
             "Rail-pad length along the track, < spacing_m; each spring is spread over it."));
  add(number("fasteners.pad_height_m", fast(&FastenerConfig::pad_height_m), "m", open_closed(0, 0.2),
             "Vertical gap from the rail foot to the slab top, taken by pad and baseplate."));

  // [slab]
  const auto slab = [](auto m) { return member(&CaseConfig::slab, m); };
  add(number("slab.thickness_m", slab(&SlabConfig::thickness_m), "m", open_closed(0, 2), "Slab thickness (CRTS II)."));
  add(number("slab.width_m", slab(&SlabConfig::width_m), "m", open_closed(0.15, 5),
             "Slab width carried by one rail (half of a 2.55 m slab)."));
  add(number("slab.E_Pa", slab(&SlabConfig::E_Pa), "Pa", gt(0), "Concrete Young's modulus."));
  add(number("slab.poisson", slab(&SlabConfig::poisson), "", closed_open(0, 0.5), "Concrete Poisson ratio."));
  add(number("slab.density_kg_per_m3", slab(&SlabConfig::density_kg_per_m3), "kg/m^3", gt(0), "Concrete density."));
  add(choice<SlabBottom>("slab.bottom", slab(&SlabConfig::bottom),
                         {{"fixed", SlabBottom::kFixed}, {"foundation", SlabBottom::kFoundation}},
                         "Slab bottom fixed, or on a Winkler foundation (foundation_stiffness_Pa_per_m)."));
  add(number("slab.foundation_stiffness_Pa_per_m", slab(&SlabConfig::foundation_stiffness_Pa_per_m), "Pa/m", ge(0),
             "Winkler modulus under the slab, > 0."))
      .used_when = {{"slab.bottom", {"foundation"}}};

  // [materials.rail], [materials.wheel]
  const std::pair<std::string, SteelConfig MaterialsConfig::*> bodies[] = {{"rail", &MaterialsConfig::rail},
                                                                           {"wheel", &MaterialsConfig::wheel}};
  for (const auto& [body, steel] : bodies) {
    const std::string p = "materials." + body + ".";
    const auto mat = [steel = steel](auto m) { return member(&CaseConfig::materials, steel, m); };
    const std::string what = body == "rail" ? "Rail steel" : "Wheel steel";
    add(number(p + "E_Pa", mat(&SteelConfig::E_Pa), "Pa", gt(0), what + " Young's modulus."));
    add(number(p + "poisson", mat(&SteelConfig::poisson), "", closed_open(0, 0.5), what + " Poisson ratio."));
    add(number(p + "density_kg_per_m3", mat(&SteelConfig::density_kg_per_m3), "kg/m^3", gt(0), what + " density."));
    add(number(p + "yield_Pa", mat(&SteelConfig::yield_Pa), "Pa", gt(0),
               what + " initial yield stress (von Mises)" +
                   (body == "rail" ? "; the weld metal yields at this x weld.yield_ratio." : ".")));
    add(choice<HardeningLaw>(p + "hardening", mat(&SteelConfig::hardening),
                          {{"bilinear", HardeningLaw::kBilinear}, {"table", HardeningLaw::kTable}, {"none", HardeningLaw::kNone}},
                          "Isotropic hardening law: bilinear (tangent_modulus_Pa), table (hardening_table) or none "
                          "(elastic-perfectly plastic)."));
    add(number(p + "tangent_modulus_Pa", mat(&SteelConfig::tangent_modulus_Pa), "Pa", ge(0),
               "Slope of stress against total strain after yield, < E_Pa."))
        .used_when = {{p + "hardening", {"bilinear"}}};
    add(hardening_table(p + "hardening_table", mat(&SteelConfig::hardening_table),
                        "[[plastic_strain, flow_stress_Pa], ...], starting at [0, "
                        "yield_Pa], strain increasing, stress not decreasing; constant after the last row."))
        .used_when = {{p + "hardening", {"table"}}};
  }

  // [contact]
  add(number("contact.friction", member(&CaseConfig::contact, &ContactConfig::friction), "", closed(0, 1),
             "Coulomb friction coefficient mu between wheel and rail."));
  add(number("contact.penalty_factor", member(&CaseConfig::contact, &ContactConfig::penalty_factor), "",
             open_closed(0, 10), "Scales the penalty stiffness estimated from the contact elements."));

  // [run]
  const auto run = [](auto m) { return member(&CaseConfig::run, m); };
  const KeySpec::Condition rolling_only{"run.mode", {"rolling"}};
  add(choice<RunMode>("run.mode", run(&RunConfig::mode), {{"rolling", RunMode::kRolling}, {"static", RunMode::kStatic}},
                      "rolling: settle at start_x_m, then roll to end_x_m; static: settle the wheel at start_x_m "
                      "under its load and stop (the Hertz validation)."));
  add(number("run.speed_kmh", run(&RunConfig::speed_kmh), "km/h", open_closed(0, 600), "Train speed."))
      .used_when = rolling_only;
  add(number("run.start_x_m", run(&RunConfig::start_x_m), "m", NumberRange{},
             "Wheel contact x (from the weld centre) where the wheel settles and rolling starts."));
  add(number("run.end_x_m", run(&RunConfig::end_x_m), "m", NumberRange{},
             "Wheel contact x where rolling ends, > start_x_m; both at least one fastener spacing inside the rail "
             "ends."))
      .used_when = rolling_only;
  add(choice<Drive>("run.drive", run(&RunConfig::drive), {{"prescribed", Drive::kPrescribed}, {"free", Drive::kFree}},
                    "prescribed: the hub is pushed along x at the speed; free: the hub starts at the speed and is "
                    "left free along x."))
      .used_when = rolling_only;
  add(number("run.history_interval_m", run(&RunConfig::history_interval_m), "m", gt(0),
             "Distance rolled between history.csv rows (and probe instants)."))
      .used_when = rolling_only;
  add(number("run.field_interval_m", run(&RunConfig::field_interval_m), "m", gt(0),
             "Distance rolled between field (VTU) outputs."))
      .used_when = rolling_only;
  add(number("run.time_step_safety", run(&RunConfig::time_step_safety), "", open_closed(0, 1),
             "Time step as a fraction of the critical (smallest dilatational transit) time step."));
  add(number("run.settle_tolerance", run(&RunConfig::settle_tolerance), "", open_open(0, 1),
             "Static settling ends when the residual force / static wheel load falls below this."));
  add(number("run.max_energy_error", run(&RunConfig::max_energy_error), "", open_closed(0, 1),
             "The run stops when the energy-balance residual exceeds this fraction of the external work."));
  add(integer("run.checkpoint_every_steps", run(&RunConfig::checkpoint_every_steps), "", ge(0),
              "Write a checkpoint (for `--resume`) every this many time steps; 0: not by steps."))
      .hashed = false;
  add(number("run.checkpoint_every_minutes", run(&RunConfig::checkpoint_every_minutes), "min", ge(0),
             "Also write one when this much wall-clock time has passed since the last; 0: not by time."))
      .hashed = false;

  // [solver]
  const auto solver = [](auto m) { return member(&CaseConfig::solver, m); };
  add(choice<HourglassType>("solver.hourglass_form", solver(&SolverConfig::hourglass_form),
                            {{"stiffness", HourglassType::kStiffness}, {"viscous", HourglassType::kViscous}},
                            "Hourglass control of the one-point hexahedra: stiffness (stored, rotated with the "
                            "element) or viscous (dissipated)."));
  add(number("solver.hourglass_coefficient", solver(&SolverConfig::hourglass_coefficient), "", closed(0, 0.5),
             "Hourglass coefficient kappa (Flanagan-Belytschko)."));
  add(number("solver.bulk_viscosity_linear", solver(&SolverConfig::bulk_viscosity_linear), "", closed(0, 1),
             "Linear bulk-viscosity coefficient C_l (compression only)."));
  add(number("solver.bulk_viscosity_quadratic", solver(&SolverConfig::bulk_viscosity_quadratic), "", closed(0, 5),
             "Quadratic bulk-viscosity coefficient C_q (compression only)."));
  add(number("solver.fixed_time_step_s", solver(&SolverConfig::fixed_time_step_s), "s", closed(0, 1e-3),
             "0: the rolling step is run.time_step_safety x the critical step; > 0: rolling uses this step "
             "regardless of stability (a step that is too large stops the run with a diagnosis, exit 4)."));
  add(number("solver.settle_time_step_ratio", solver(&SolverConfig::settle_time_step_ratio), "", closed(1, 100),
             "Settling runs at this multiple of the rolling step, reached by mass scaling (the static "
             "solution does not depend on the masses)."));
  add(integer("solver.settle_max_steps", solver(&SolverConfig::settle_max_steps), "", closed(100, 10000000),
              "Settling that has not converged after this many steps stops the run (exit 4)."));

  // [mesh]
  const auto mesh = [](auto m) { return member(&CaseConfig::mesh, m); };
  const auto preset_note = [](double MeshPresetSizes::*size) {
    std::string s;
    for (const auto& [label, p] : {std::pair{"coarse", MeshPreset::kCoarse}, std::pair{"medium", MeshPreset::kMedium},
                                   std::pair{"paper", MeshPreset::kPaper}})
      s += (s.empty() ? "" : " / ") + shortest_number(mesh_preset_sizes(p).*size) + " " + label;
    return "from preset: " + s;
  };
  add(choice<MeshPreset>("mesh.preset", mesh(&MeshConfig::preset),
                         {{"coarse", MeshPreset::kCoarse}, {"medium", MeshPreset::kMedium}, {"paper", MeshPreset::kPaper}},
                         "Mesh resolution: coarse (minutes on 2 cores), medium, paper (the study's 1.5 mm contact "
                         "elements)."));
  add(number("mesh.contact_size_m", mesh(&MeshConfig::contact_size_m), "m", open_closed(0, 0.05),
             "Element size in the fine contact zone; stating it overrides the preset. short_wavelength_m >= 5 x "
             "this."))
      .default_note = preset_note(&MeshPresetSizes::contact_size_m);
  add(number("mesh.coarse_size_m", mesh(&MeshConfig::coarse_size_m), "m", open_closed(0, 0.5),
             "Largest element size far from the contact zone, >= contact_size_m; stating it overrides the preset."))
      .default_note = preset_note(&MeshPresetSizes::coarse_size_m);
  add(number("mesh.grading_ratio", mesh(&MeshConfig::grading_ratio), "", open_closed(1, 3),
             "Largest size ratio between neighbouring elements."));
  add(number("mesh.fine_zone_start_m", mesh(&MeshConfig::fine_zone_start_m), "m", NumberRange{},
             "Start x of the finest rail/wheel zone (around the weld and the P2 region)."));
  add(number("mesh.fine_zone_end_m", mesh(&MeshConfig::fine_zone_end_m), "m", NumberRange{},
             "End x of the finest zone, > fine_zone_start_m, inside the rail."));

  // [output]
  const auto out = [](auto m) { return member(&CaseConfig::output, m); };
  add(boolean("output.fields", out(&OutputConfig::fields), "Write fields.pvd and fields/*.vtu for ParaView."));
  add(boolean("output.images", out(&OutputConfig::images), "Write the case's pictures into images/."));
  add(integer("output.image_width_px", out(&OutputConfig::image_width_px), "px", closed(64, 8192),
              "Picture width."));
  add(integer("output.image_height_px", out(&OutputConfig::image_height_px), "px", closed(64, 8192),
              "Picture height."));
  const std::pair<const char*, double OutputConfig::*> instants[] = {
      {"output.image_before_x_m", &OutputConfig::image_before_x_m},
      {"output.image_weld_x_m", &OutputConfig::image_weld_x_m},
      {"output.image_after_x_m", &OutputConfig::image_after_x_m}};
  for (const auto& [key, field] : instants)
    add(number(key, out(field), "m", NumberRange{},
               "Wheel position of the still pictures before / on / after the weld: the field output nearest to it "
               "(one outside the saved range is skipped with a note)."))
        .used_when = rolling_only;
  add(choice<PictureField>("output.field", out(&OutputConfig::field),
                           {{"von_mises", PictureField::kVonMises},
                            {"plastic_strain", PictureField::kPlasticStrain},
                            {"contact_pressure", PictureField::kContactPressure},
                            {"displacement", PictureField::kDisplacement}},
                           "Field of the contour pictures and the animation: von Mises stress and equivalent plastic "
                           "strain (cell values averaged onto the nodes), contact pressure, displacement magnitude "
                           "(the wheel's rigid motion removed)."));
  add(number("output.deformation_scale", out(&OutputConfig::deformation_scale), "", closed(0, 1e5),
             "Drawn deformation = this x the computed one (0: the reference shape); the wheel's rigid motion is "
             "drawn at scale 1."));
  add(boolean("output.show_slab", out(&OutputConfig::show_slab), "Draw the concrete slab under the rail."));
  add(integer("output.contour_bands", out(&OutputConfig::contour_bands), "", closed(2, 32),
              "Number of colour bands of the contour legend."));
  add(number("output.contour_max", out(&OutputConfig::contour_max), "field unit", ge(0),
             "Top of the colour scale in the field's SI unit (Pa, -, Pa, m); 0: the largest drawn value over all "
             "field outputs. The weld view's residual stress keeps its own scale."));
  add(number("output.closeup_radius_m", out(&OutputConfig::closeup_radius_m), "m", open_closed(0, 1),
             "Radius of the region shown by the contact and section views around the contact point."));
  add(boolean("output.animation", out(&OutputConfig::animation),
              "Write the animation of the pass, one frame per field output: images/animation/FIELD_VIEW_NNNN.png, "
              "FIELD_VIEW.gif, and FIELD_VIEW.mp4 when an ffmpeg program is on PATH."))
      .used_when = rolling_only;
  add(choice<AnimationView>("output.animation_view", out(&OutputConfig::animation_view),
                            {{"overview", AnimationView::kOverview},
                             {"contact", AnimationView::kContact},
                             {"section", AnimationView::kSection},
                             {"custom", AnimationView::kCustom}},
                            "View of the animation; custom: the output.camera_* keys."))
      .used_when = rolling_only;
  add(number("output.animation_fps", out(&OutputConfig::animation_fps), "1/s", open_closed(0, 50),
             "Frames per second of the GIF and MP4 (one frame per field output)."))
      .used_when = rolling_only;
  add(number("output.camera_azimuth_deg", out(&OutputConfig::camera_azimuth_deg), "deg", closed(-360, 360),
             "Custom view (`railweld render --view custom`, output.animation_view = \"custom\"): direction from the "
             "contact point to the eye, measured in the x-y plane from +x toward +y (-90: from the field side)."));
  add(number("output.camera_elevation_deg", out(&OutputConfig::camera_elevation_deg), "deg", open_open(-90, 90),
             "Custom view: elevation of the eye above the horizontal plane through the contact point."));
  add(number("output.camera_distance_m", out(&OutputConfig::camera_distance_m), "m", open_closed(0, 100),
             "Custom view: distance from the contact point to the eye."));
  add(number("output.camera_fov_deg", out(&OutputConfig::camera_fov_deg), "deg", open_open(0, 170),
             "Custom view: vertical field of view."));

  // [limits]
  const auto lim = [](auto m) { return member(&CaseConfig::limits, m); };
  add(number("limits.memory_limit_GiB", lim(&LimitsConfig::memory_limit_GiB), "GiB", ge(0),
             "A run whose memory estimate exceeds this is refused before it starts; 0: the machine's physical "
             "memory."))
      .hashed = false;
  add(number("limits.disk_limit_GiB", lim(&LimitsConfig::disk_limit_GiB), "GiB", ge(0),
             "A run whose output estimate (fields, images, history, checkpoints) exceeds this is refused before it "
             "starts; 0: the free space where the output goes (always checked)."))
      .hashed = false;
  return t;
}

std::string quoted_list(const std::vector<std::string>& items, std::string_view last_joint) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += i + 1 == items.size() ? last_joint : std::string_view(", ");
    s += "\"" + items[i] + "\"";
  }
  return s;
}

std::string escape_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\t' || ch == '\n' || ch == '\r') {  // the escapes TOML and JSON share
      out += ch == '\t' ? "\\t" : ch == '\n' ? "\\n" : "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string number_literal(double v, ValueStyle style) {
  std::string s = shortest_number(v);
  if (style == ValueStyle::kToml && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string_view section_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string_view leaf_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

// Typos and words left out (closest_match), or the right key in the wrong section.
std::string suggest_key(std::string_view key) {
  std::vector<std::string> names;
  for (const KeySpec& k : case_schema()) names.push_back(k.name);
  if (std::string near = closest_match(key, names); !near.empty()) return near;
  const std::string leaf = lowercase(leaf_of(key));
  for (const KeySpec& k : case_schema())
    if (lowercase(k.leaf()) == leaf) return k.name;
  return "";
}

}  // namespace

bool is_case_table(std::string_view name) {
  for (const std::string& s : case_sections())
    if (s == name || (s.size() > name.size() && s.compare(0, name.size(), name) == 0 && s[name.size()] == '.'))
      return true;
  return false;
}

std::string unknown_key_message(std::string_view key) {
  if (const std::string near = suggest_key(key); !near.empty()) return "unknown key (did you mean " + near + "?)";
  const std::string_view section = section_of(key);
  std::string leaves;
  for (const KeySpec& k : case_schema())
    if (k.section() == section) leaves += (leaves.empty() ? "" : ", ") + std::string(k.leaf());
  if (!leaves.empty()) return "unknown key (expected one of the [" + std::string(section) + "] keys: " + leaves + ")";
  return "unknown key (expected a key of the case schema: `railweld keys` lists them)";
}

std::string unknown_section_message(std::string_view name) {
  if (name == "sweep" || name == "grid") return "unknown section (a sweep file's section: run it with `railweld sweep`)";
  std::vector<std::string> tables = case_sections();
  tables.emplace_back("materials");
  const std::string near = closest_match(name, tables);
  if (!near.empty()) return "unknown section (did you mean [" + near + "]?)";
  std::string all;
  for (const std::string& s : case_sections()) all += (all.empty() ? "[" : ", [") + s + "]";
  return "unknown section (expected one of " + all + ")";
}


bool NumberRange::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string NumberRange::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "any";
  if (!has_hi) return (lo_open ? "> " : ">= ") + shortest_number(lo);
  if (!has_lo) return (hi_open ? "< " : "<= ") + shortest_number(hi);
  return (lo_open ? "(" : "[") + shortest_number(lo) + ", " + shortest_number(hi) + (hi_open ? ")" : "]");
}

std::string unused_reason(const KeySpec& spec, const CaseConfig& c) {
  if (!spec.used_when) return "";
  const std::string now = std::get<std::string>(find_case_key(spec.used_when->key)->get(c));
  const auto& ok = spec.used_when->values;
  return std::find(ok.begin(), ok.end(), now) != ok.end() ? "" : "it has no effect with " + stated(c, spec.used_when->key);
}

std::string used_when_text(const KeySpec& spec) {
  if (!spec.used_when) return "";
  std::string values;
  for (const std::string& v : spec.used_when->values) values += (values.empty() ? "\"" : " or \"") + v + "\"";
  return spec.used_when->key + " = " + values;
}

std::string_view KeySpec::section() const { return std::string_view(name).substr(0, name.rfind('.')); }
std::string_view KeySpec::leaf() const { return std::string_view(name).substr(name.rfind('.') + 1); }

const std::vector<KeySpec>& case_schema() {
  static const std::vector<KeySpec> schema = build_schema();
  return schema;
}

const KeySpec* find_case_key(std::string_view name) {
  static const std::map<std::string, const KeySpec*, std::less<>> index = [] {
    std::map<std::string, const KeySpec*, std::less<>> m;
    for (const KeySpec& k : case_schema()) m.emplace(k.name, &k);
    return m;
  }();
  const auto it = index.find(name);
  return it == index.end() ? nullptr : it->second;
}

const std::vector<std::string>& case_sections() {
  static const std::vector<std::string> sections = [] {
    std::vector<std::string> s;
    for (const KeySpec& k : case_schema())
      if (s.empty() || s.back() != k.section()) s.emplace_back(k.section());
    return s;
  }();
  return sections;
}

std::string expected_text(const KeySpec& spec) {
  const std::string unit = spec.unit.empty() ? "" : " [" + spec.unit + "]";
  const std::string range = spec.extra_range_text.empty() ? spec.range.text() : spec.extra_range_text;
  const bool interval = range.front() == '(' || range.front() == '[';
  const std::string bounds = range == "any" ? "" : (interval ? " in " : " ") + range;
  switch (spec.kind) {
    case KeyKind::kNumber: return "a number" + bounds + unit;
    case KeyKind::kInteger: return "an integer" + bounds + unit;
    case KeyKind::kBool: return "true or false";
    case KeyKind::kString: return "a string";
    case KeyKind::kChoice: return "one of " + quoted_list(spec.choices, " or ");
    case KeyKind::kProfile: return quoted_list(spec.choices, ", ") + " or a path to a .csv file of " + spec.unit + " points";
    case KeyKind::kCsvPath: return "a path to a .csv file of " + spec.unit + " points";
    case KeyKind::kPairTable: return "an array of " + spec.unit + " pairs";
  }
  return "";
}

std::string check_value(const KeySpec& spec, KeyValue& value) {
  const std::string expected = " (expected " + expected_text(spec) + ")";
  switch (spec.kind) {
    case KeyKind::kNumber:
    case KeyKind::kInteger: {
      const double v = spec.kind == KeyKind::kNumber ? std::get<double>(value)
                                                     : static_cast<double>(std::get<std::int64_t>(value));
      if (!std::isfinite(v)) return "not a finite number" + expected;
      if (!spec.range.contains(v)) return format_value(value, ValueStyle::kText) + " is out of range" + expected;
      break;
    }
    case KeyKind::kChoice: {
      std::string& s = std::get<std::string>(value);
      if (canonicalise(spec.choices, s)) return "";
      const std::string near = closest_match(s, spec.choices);
      return escape_string(s) + " is not an allowed value" +
             (near.empty() ? expected : " (expected " + expected_text(spec) + "; did you mean \"" + near + "\"?)");
    }
    case KeyKind::kProfile: {
      std::string& s = std::get<std::string>(value);
      if (canonicalise(spec.choices, s)) return "";
      for (const auto& [name, why] : spec.unavailable)
        if (lowercase(name) == lowercase(s)) return "\"" + name + "\" is not available: " + why + expected;
      if (!ends_with_csv(s)) return "unknown profile " + escape_string(s) + expected;
      break;
    }
    case KeyKind::kCsvPath: {
      const std::string& s = std::get<std::string>(value);
      if (!s.empty() && !ends_with_csv(s)) return escape_string(s) + " is not a .csv file" + expected;
      break;
    }
    case KeyKind::kPairTable:
      for (const auto& row : std::get<PairTable>(value))
        if (!std::isfinite(row[0]) || !std::isfinite(row[1])) return "a value that is not a finite number" + expected;
      break;
    case KeyKind::kBool:
    case KeyKind::kString: break;
  }
  if (spec.extra_check) {
    std::string problem = spec.extra_check(value);
    if (!problem.empty()) return problem.find("(expected") == std::string::npos ? problem + expected : problem;
  }
  return "";
}

std::string shortest_number(double v) {
  if (v == 0) return "0";  // also folds -0
  char buf[40];
  int digits = 1;  // fewest significant digits that read back to exactly v
  for (; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
  const std::string sci = buf;
  const int exponent = std::atoi(sci.c_str() + sci.find('e') + 1);
  if (exponent >= -4 && exponent < 5) {  // plain decimals read best here: 7000, 0.43, 0.001
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - exponent), v);
    return buf;
  }
  // 1.176e+06 -> 1.176e6, 1e-05 -> 1e-5
  return sci.substr(0, sci.find('e')) + "e" + std::to_string(exponent);
}

std::string format_value(const KeyValue& value, ValueStyle style) {
  struct Visitor {
    ValueStyle style;
    std::string operator()(double v) const { return number_literal(v, style); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return escape_string(v); }
    std::string operator()(const PairTable& t) const {
      std::string s = "[";
      for (std::size_t i = 0; i < t.size(); ++i)
        s += (i ? ", [" : "[") + number_literal(t[i][0], style) + ", " + number_literal(t[i][1], style) + "]";
      return s + "]";
    }
  };
  return std::visit(Visitor{style}, value);
}

}  // namespace rw
