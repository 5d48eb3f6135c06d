// The resolved scenario as YAML (--print-config, a sweep case's config.yaml): every value the
// run uses, defaults filled in, readable back by LoadScenario to the same Scenario. One
// function per top-level section; a new section is one more function in kSections.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>

#include "scole/core/shortest_text.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;  // as in scenario_file.cpp

/// A number in the printed config (reads back to exactly the same double).
std::string Num(double v) { return ShortestText(v); }

/// Degrees that the reader (which multiplies by kDeg) turns back into exactly `rad`: the
/// shortest of the few doubles next to rad / kDeg that do.
std::string Degrees(double rad) {
  const double x = rad / kDeg;
  std::string best;
  double c = x;
  for (int k = 0; k < 4; ++k) c = std::nextafter(c, -HUGE_VAL);
  for (int k = 0; k < 9; ++k, c = std::nextafter(c, HUGE_VAL)) {
    const std::string t = Num(c);
    if (c * kDeg == rad && (best.empty() || t.size() < best.size())) best = t;
  }
  return best.empty() ? Num(x) : best;
}

std::string Bool(bool b) { return b ? "true" : "false"; }

/// A flow list, [a, b, c].
std::string Flow(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) s += ", ";
    s += items[i];
  }
  s += ']';
  return s;
}

std::string Vec3Text(const Vec3& v) { return Flow({Num(v.x()), Num(v.y()), Num(v.z())}); }

/// A string as a YAML scalar: plain when safe, else double-quoted.
std::string Str(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || std::string("_./-+").find(c) != std::string::npos);
  if (plain && s != "true" && s != "false" && s != "null" && s != "~" && !std::isdigit(static_cast<unsigned char>(s[0])))
    return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

std::string AbsolutePath(const std::string& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

/// Block-style YAML, two spaces per level.
class Writer {
 public:
  void Key(int depth, const std::string& key, const std::string& value) {
    text_ += std::string(2 * depth, ' ') + key + ": " + value + "\n";
  }
  void Map(int depth, const std::string& key) { text_ += std::string(2 * depth, ' ') + key + ":\n"; }
  void Item(int depth, const std::string& value) { text_ += std::string(2 * depth, ' ') + "- " + value + "\n"; }
  void Comment(int depth, const std::string& c) { text_ += std::string(2 * depth, ' ') + "# " + c + "\n"; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::string List(const std::vector<double>& v) {
  std::vector<std::string> items;
  for (double x : v) items.push_back(Num(x));
  return Flow(items);
}

void PrintModel(const Scenario& s, Writer& w) { w.Key(0, "model", Str(AbsolutePath(s.model_file))); }

void PrintEnvironment(const Scenario& s, Writer& w) {
  const EnvironmentConfig& e = s.environment;
  w.Map(0, "environment");
  w.Key(1, "type", ToString(e.type));
  if (e.type == EnvironmentType::kLaboratory)
    w.Key(1, "gravity", e.gravity == s.model.units.standard_gravity ? "standard" : Num(e.gravity));
  if (e.type == EnvironmentType::kOrbit) {
    w.Key(1, "altitude", Num(e.altitude));
    w.Key(1, "eccentricity", Num(e.eccentricity));
    w.Key(1, "attitude", Str(e.attitude));
  }
}

void PrintModes(const Scenario& s, Writer& w) {
  w.Map(0, "modes");
  w.Key(1, "count", std::to_string(s.modes.count));
  w.Key(1, "preload", Bool(s.modes.preload));
  w.Key(1, "rigid_gravity", Bool(s.modes.rigid_gravity));
  w.Key(1, "rotation_coupling", Bool(s.modes.rotation_coupling));
}

void PrintReference(const Scenario& s, Writer& w) {
  if (s.reference) w.Key(0, "reference", Str(AbsolutePath(s.reference_file)));
}

void PrintSolver(const SimulationConfig& c, Writer& w) {
  w.Map(1, "solver");
  w.Key(2, "method", c.method);
  w.Key(2, "rtol", Num(c.rtol));
  w.Key(2, "atol", Num(c.atol));
  w.Key(2, "max_order", std::to_string(c.max_order));
}

void PrintSimulation(const Scenario& s, Writer& w) {
  if (!s.simulation) return;
  const SimulationConfig& c = *s.simulation;
  w.Map(0, "simulation");
  w.Key(1, "equations", ToString(c.equations));
  w.Key(1, "modes", std::to_string(c.modes));
  if (s.environment.type == EnvironmentType::kLaboratory) w.Key(1, "cable_modes", std::to_string(c.cable_modes));
  w.Key(1, "stiffening", c.consistent_stiffening ? "consistent" : "conventional");
  if (c.duration > 0)
    w.Key(1, "duration", Num(c.duration));
  else
    w.Comment(1, "duration: the maneuver's end + 2 s (the default)");
  w.Key(1, "output_step", Num(c.output_step));
  w.Key(1, "damping_ratio", Num(c.damping_ratio));
  PrintSolver(c, w);
  w.Map(1, "initial");
  w.Key(2, "angular_velocity", Vec3Text(c.initial_angular_velocity));
  w.Key(2, "mode_amplitude", Num(c.initial_mode_amplitude));
  if (!c.export_times.empty()) w.Key(1, "export_matrices_at", List(c.export_times));
  if (!c.eigen_times.empty()) w.Key(1, "eigenvalues_at", List(c.eigen_times));
  w.Key(1, "eigen_count", std::to_string(c.eigen_count));
}

std::string AxisText(const Vec3& a) {
  for (int k = 0; k < 3; ++k) {
    if (a == Vec3::Unit(k)) return std::string(1, "xyz"[k]);
    if (a == -Vec3::Unit(k)) return std::string("-") + "xyz"[k];
  }
  return Vec3Text(a);
}

void PrintManeuver(const Scenario& s, Writer& w) {
  if (!s.simulation) return;  // a maneuver needs a simulation section
  const ManeuverConfig& m = s.maneuver;
  using T = ManeuverConfig::Type;
  w.Map(0, "maneuver");
  w.Key(1, "type", m.type == T::kNone ? "none" : m.type == T::kBangBang ? "bang_bang"
                   : m.type == T::kCycloid ? "cycloid" : "table");
  if (m.type == T::kNone) return;
  if (m.translation) w.Key(1, "motion", "translation");
  w.Key(1, "axis", AxisText(m.axis));
  if (m.translation) {
    w.Key(1, "distance", Num(m.angle));
  } else if (m.type == T::kTable) {
    w.Map(1, "table");
    for (std::size_t i = 0; i < m.table_time.size(); ++i)
      w.Item(2, Flow({Num(m.table_time[i]), Degrees(m.table_angle[i])}));
  } else {
    w.Key(1, "angle_deg", Degrees(m.angle));
  }
  if (m.type == T::kBangBang) {
    w.Key(1, m.translation ? "max_force" : "max_moment", Num(m.max_moment));
    w.Key(1, "actuator_rate", Num(m.actuator_rate));
    if (m.sample_period > 0) w.Key(1, "sample_period", Num(m.sample_period));
  }
  if (m.type == T::kCycloid) w.Key(1, "duration", Num(m.duration));
  if (!m.translation) w.Key(1, "about", Str(m.about));
}

void PrintActuation(const Scenario& s, Writer& w) {
  if (s.actuation.schemes.empty()) return;
  w.Map(0, "actuation");
  w.Map(1, "schemes");
  for (const maneuver::SchemeSpec& sc : s.actuation.schemes) {
    w.Item(2, "name: " + Str(sc.name));
    w.Key(3, "type", maneuver::ToString(sc.type));
    if (sc.type != maneuver::SchemeSpec::Type::kDiscrete) continue;
    // The reader's six body actuators (shuttle_actuators: true) come first when present.
    std::size_t first = 0;
    if (sc.actuators.size() >= 6) {
      bool six = true;
      for (int k = 0; k < 6; ++k) {
        const maneuver::Actuator& a = sc.actuators[k];
        six = six && a.name == std::string(k < 3 ? "shuttle_f" : "shuttle_m") + "xyz"[k % 3] &&
              (a.kind == maneuver::Actuator::Kind::kForce) == (k < 3) && a.direction == Vec3::Unit(k % 3) &&
              a.point == Vec3::Zero();
      }
      if (six) first = 6;
    }
    w.Key(3, "shuttle_actuators", Bool(first == 6));
    if (first == sc.actuators.size()) continue;
    w.Map(3, "actuators");
    for (std::size_t j = first; j < sc.actuators.size(); ++j) {
      const maneuver::Actuator& a = sc.actuators[j];
      const bool force = a.kind == maneuver::Actuator::Kind::kForce;
      std::string item = "{name: " + Str(a.name) + ", " + (force ? "force: " : "moment: ") + AxisText(a.direction);
      if (force) {  // the point by name (the reader resolves it)
        std::string point;
        for (const auto& p : s.model.points)
          if (p.x == a.point) point = p.name;
        item += ", point: " + Str(point);
      }
      w.Item(4, item + "}");
    }
  }
}

void PrintOutput(const Scenario& s, Writer& w) {
  if (!s.pictures) return;
  const PicturesConfig& o = *s.pictures;
  w.Map(0, "output");
  w.Key(1, "plots", Bool(o.plots));
  w.Key(1, "paraview", Bool(o.paraview));
  w.Key(1, "paraview_step", Num(o.paraview_step));
  w.Key(1, "hdf5", Bool(o.hdf5));
  w.Map(1, "timelapse");
  w.Key(2, "times", List(o.timelapse.times));
  w.Key(2, "amplification", Num(o.timelapse.amplification));
  w.Key(2, "view", AxisText(o.timelapse.view));
  w.Key(2, "up", AxisText(o.timelapse.up));
  w.Key(2, "width", std::to_string(o.timelapse.width));
  w.Key(2, "height", std::to_string(o.timelapse.height));
  w.Map(1, "frames");
  w.Key(2, "times", List(o.frames.times));
  w.Key(2, "amplification", Num(o.frames.amplification));
  w.Key(2, "width", std::to_string(o.frames.width));
  w.Key(2, "height", std::to_string(o.frames.height));
  w.Map(1, "modes");
  w.Key(2, "count", std::to_string(o.modes.count));
  w.Key(2, "amplification", Num(o.modes.amplification));
  w.Key(2, "view", AxisText(o.modes.view));
  w.Key(2, "up", AxisText(o.modes.up));
  w.Key(2, "width", std::to_string(o.modes.width));
  w.Key(2, "height", std::to_string(o.modes.height));
  w.Key(2, "frames", Bool(o.modes.frames));
}

using SectionPrinter = void (*)(const Scenario&, Writer&);
constexpr SectionPrinter kSections[] = {PrintModel, PrintEnvironment, PrintModes,      PrintReference,
                                        PrintSimulation, PrintManeuver,   PrintActuation, PrintOutput};

}  // namespace

std::string PrintScenario(const Scenario& s) {
  Writer w;
  w.Comment(0, "scole-sim: the resolved scenario of " + AbsolutePath(s.file) + " (defaults filled in)");
  for (SectionPrinter p : kSections) p(s, w);
  return w.text();
}

}  // namespace scole::sim
