// Reading a sweep file and expanding it into cases (docs/config.md, "Sweeps").
#include <cstdio>
#include <cstdint>
#include <random>

#include "scole/core/shortest_text.hpp"
#include "scole/io/config_node.hpp"
#include "scole/sweep/sweep_spec.hpp"

namespace scole::sweep {

using io::ConfigOverride;
using io::ConfigNode;

namespace {

/// The most cases a sweep may have (docs/config.md, "Size limits"): case ids are 4+ digits of
/// an int, and a million case directories is already more than a file system likes.
constexpr std::size_t kMaxCases = 1000000;

/// A parameter of the grid (listed values) or of the random draws (uniform on [lo, hi]).
struct Parameter {
  std::string key;
  std::vector<ConfigOverride> values;  // grid
  double lo = 0, hi = 0;               // uniform
  SourceLocation uniform_at;
  bool uniform = false;
};

/// Checks a key path's syntax (as --set does); the value is checked when the case runs.
std::string KeyPath(const ConfigNode& r) {
  const std::string key = r.AsString();
  try {
    io::ParseSetArgument(key + "=0");
  } catch (const InputError&) {
    r.Fail("not a key path", key, "map keys joined by '.', list elements as [i] (e.g. maneuver.max_moment)");
  }
  return key;
}

ConfigOverride Override(const std::string& key, const ConfigNode& value) {
  if (value.IsNull()) value.Fail("missing value", "", "a YAML value");
  return {key, value.FlowText(), value.where()};
}

Parameter ReadParameter(const ConfigNode& r) {
  r.ExpectMap({"key", "values", "uniform"});
  Parameter p;
  p.key = KeyPath(r["key"]);
  if (r.Has("values") == r.Has("uniform"))
    r.Fail("a parameter has either 'values' (a grid axis) or 'uniform' (random draws)", "",
           "values: [a, b, ...] or uniform: [lo, hi]");
  if (r.Has("values")) {
    const ConfigNode v = r["values"];
    v.ExpectSequence();
    if (v.size() == 0) v.Fail("no values", "[]", "one or more values");
    for (std::size_t i = 0; i < v.size(); ++i) p.values.push_back(Override(p.key, v.At(i)));
    return p;
  }
  const ConfigNode u = r["uniform"];
  u.ExpectSequence();
  if (u.size() != 2) u.Fail("expected [lo, hi]", std::to_string(u.size()) + " numbers", "[lo, hi]");
  p.uniform = true;
  p.lo = u.At(0).AsDouble();
  p.hi = u.At(1).AsDouble();
  if (!(p.lo < p.hi)) u.Fail("empty interval", ShortestText(p.lo) + ", " + ShortestText(p.hi), "lo < hi");
  p.uniform_at = u.where();
  return p;
}

/// A uniform draw on [lo, hi) from 53 random bits: the same on every platform (the standard
/// fixes mt19937_64's sequence, not uniform_real_distribution's).
double Draw(std::mt19937_64& g, double lo, double hi) {
  const double u = static_cast<double>(g() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

void AddColumn(SweepSpec& s, const std::string& key) {
  for (const auto& k : s.parameter_keys)
    if (k == key) return;
  s.parameter_keys.push_back(key);
}

/// The grid (Cartesian product of the listed values, the first parameter varying slowest),
/// times `samples` draws of the uniform parameters at each grid point. Refuses more than
/// kMaxCases cases, counting the `extra_cases` listed under `cases` too.
void ExpandGrid(SweepSpec& s, const std::vector<Parameter>& params, int samples, std::uint64_t seed,
                std::size_t extra_cases, const ConfigNode& where) {
  // Counted before any case is made, each product checked against the limit before it is
  // formed (so nothing overflows: 1024 values on each of 7 axes are 2^70 cases).
  std::size_t grid = 1;
  std::string count;  // the product as the user sees it ("1024 x 1024 x ...")
  bool too_many = false;
  for (const auto& p : params) {
    if (p.uniform) continue;
    count += (count.empty() ? "" : " x ") + std::to_string(p.values.size());
    too_many = too_many || p.values.size() > kMaxCases / grid;
    if (!too_many) grid *= p.values.size();
  }
  const std::size_t n = static_cast<std::size_t>(samples);
  if (samples > 1) count += " x " + std::to_string(samples) + " samples";
  too_many = too_many || n > kMaxCases / grid;
  if (too_many || grid * n + extra_cases > kMaxCases)
    where.Fail("too many cases", (too_many ? count : std::to_string(grid * n)) +
                                     (extra_cases ? " + " + std::to_string(extra_cases) + " listed" : ""),
               "at most " + std::to_string(kMaxCases) + " cases in all");
  std::mt19937_64 g(seed);
  for (std::size_t point = 0; point < grid; ++point) {
    for (int k = 0; k < samples; ++k) {
      SweepCase c;
      c.id = static_cast<int>(s.cases.size());
      std::size_t rest = point;
      std::size_t stride = grid;
      for (const auto& p : params) {
        if (p.uniform) {
          c.overrides.push_back({p.key, ShortestText(Draw(g, p.lo, p.hi)), p.uniform_at});
          continue;
        }
        stride /= p.values.size();
        c.overrides.push_back(p.values[rest / stride]);
        rest %= stride;
      }
      s.cases.push_back(std::move(c));
    }
  }
}

void ReadCases(SweepSpec& s, const ConfigNode& r) {
  r.ExpectSequence();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const ConfigNode c = r.At(i);
    if (!c.IsMap()) c.Fail("a case is a map of key paths to values", "", "{maneuver.max_moment: 20, ...}");
    SweepCase sc;
    sc.id = static_cast<int>(s.cases.size());
    for (const auto& [key, value] : c.Items()) {
      try {
        io::ParseSetArgument(key + "=0");
      } catch (const InputError&) {
        value.Fail("not a key path", key, "map keys joined by '.', list elements as [i]");
      }
      AddColumn(s, key);
      sc.overrides.push_back(Override(key, value));
    }
    s.cases.push_back(std::move(sc));
  }
}

}  // namespace

std::vector<ConfigOverride> CaseOverrides(const SweepSpec& spec, const SweepCase& c) {
  std::vector<ConfigOverride> all = spec.base_overrides;
  all.insert(all.end(), c.overrides.begin(), c.overrides.end());
  return all;
}

std::string CaseDirName(int id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "case-%04d", id);
  return buf;
}

SweepSpec LoadSweep(const std::string& path) {
  const ConfigNode root = ConfigNode::Load(path);
  root.ExpectMap({"base", "parameters", "samples", "seed", "cases", "report"});
  SweepSpec s;
  s.file = path;
  const ConfigNode base = root["base"];
  s.base = io::ResolvePath(path, base.AsString());
  try {
    static_cast<void>(ConfigNode::Load(s.base));  // readable, or the sweep file's line says why
  } catch (const InputError& e) {
    base.Fail(std::string("cannot read the base scenario: ") + e.what(), base.AsString(),
              "a scenario file, relative to the sweep file");
  }

  std::vector<Parameter> params;
  if (root.Has("parameters")) {
    const ConfigNode p = root["parameters"];
    p.ExpectSequence();
    for (std::size_t i = 0; i < p.size(); ++i) {
      params.push_back(ReadParameter(p.At(i)));
      AddColumn(s, params.back().key);
    }
  }
  bool uniform = false;
  for (const auto& p : params) uniform = uniform || p.uniform;
  if (uniform != root.Has("samples"))
    (uniform ? root : root["samples"])
        .Fail(uniform ? "uniform parameters need 'samples' (draws per grid point) and 'seed'"
                      : "'samples' without a uniform parameter",
              "", uniform ? "samples: N, seed: S" : "a parameter {key, uniform: [lo, hi]}, or remove the key");
  int samples = 1;
  std::uint64_t seed = 0;
  if (uniform) {
    samples = root["samples"].AsInt();
    if (samples < 1 || samples > 1000000) root["samples"].Fail("out of range", std::to_string(samples), "1 to 1000000");
    const int sd = root["seed"].AsInt();
    if (sd < 0) root["seed"].Fail("must not be negative", std::to_string(sd), "an integer >= 0");
    seed = static_cast<std::uint64_t>(sd);
  } else if (root.Has("seed")) {
    root["seed"].Fail("'seed' without a uniform parameter", "", "remove the key");
  }
  const std::size_t listed = root.Has("cases") && root["cases"].IsSequence() ? root["cases"].size() : 0;
  if (listed > kMaxCases) root["cases"].Fail("too many cases", std::to_string(listed), "at most 1000000 cases in all");
  if (!params.empty()) ExpandGrid(s, params, samples, seed, listed, root["parameters"]);
  if (root.Has("cases")) ReadCases(s, root["cases"]);
  if (s.cases.empty()) root.Fail("no cases", "", "'parameters' and/or 'cases'");

  if (root.Has("report")) {
    const ConfigNode r = root["report"];
    r.ExpectSequence();
    for (std::size_t i = 0; i < r.size(); ++i) s.report.push_back(KeyPath(r.At(i)));
  }
  return s;
}

}  // namespace scole::sweep
