// apps/cli_common.cpp — what every command of the wsan tool shares: option validators, the delay-model
// parser, scenario loading with warnings, the output-overwrites-input check.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "cli_common.hpp"

namespace wsan::cli {
namespace {
/// The whole of `text` as a double (strtod, so subnormals such as 1e-320 are numbers; stod threw on them),
/// or nullopt when it is empty or has anything after the number. nan and inf are numbers here.
std::optional<double> whole_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}
}  // namespace

/// "fixed:1", "uniform:0.5,1.5", "exponential:1" (or "exp:1").
delay_model parse_delay(const std::string& s) {
  const auto colon = s.find(':');
  const std::string kind = s.substr(0, colon);
  std::vector<double> args;
  if (colon != std::string::npos) {
    std::stringstream ss(s.substr(colon + 1));
    std::string tok;
    while (std::getline(ss, tok, ',')) {
      const auto v = whole_number(tok);
      if (!v) throw usage_error("--delay: \"" + tok + "\" is not a number");
      if (!std::isfinite(*v)) throw usage_error("--delay: \"" + tok + "\" is not finite");
      args.push_back(*v);
    }
  }
  delay_model d;
  if (kind == "fixed" && args.size() == 1) d = delay_model::fixed(args[0]);
  else if (kind == "uniform" && args.size() == 2) d = delay_model::uniform(args[0], args[1]);
  else if ((kind == "exponential" || kind == "exp") && args.size() == 1) d = delay_model::exponential(args[0]);
  else throw usage_error("--delay: expected fixed:D, uniform:A,B or exponential:MEAN, got \"" + s + "\"");
  try { d.validate(); } catch (const std::invalid_argument& e) { throw usage_error(std::string("--delay: ") + e.what()); }
  return d;
}
scenario load_scenario_warning(const std::string& path, const scenario_options& so) {
  scenario sc = load_scenario(path, so);
  for (const auto& w : sc.warnings) std::cerr << "wsan: warning: " << w << "\n";
  return sc;
}

scenario checked_given(const world& w, const scenario_options& so) {
  if (so.require_targets && w.targets.empty()) throw scenario_error("<in-memory world>: the scenario has no targets (expected at least one level-0 node)");
  return scenario{};
}

void require_positions_and_ugv(const world& w, std::size_t ugv, const std::string& command, const std::string& source) {
  if (w.positions.empty()) throw scenario_error(source + ": " + command + " needs node positions (graph-only scenarios cannot be navigated)");
  if (w.ugvs.empty()) throw scenario_error(source + ": ugvs: " + command + " needs at least one UGV; the scenario has none");
  if (ugv >= w.ugvs.size()) throw usage_error("--ugv: the scenario has " + std::to_string(w.ugvs.size()) + " UGVs");
}

/// Every floating-point option refuses nan and ±inf (and 1e999, which strtod makes inf): a non-finite
/// value used to slip past every range check ("--ra nan" became the default, "--seconds nan" exited at
/// once, "tour --P inf" gave cost=inf; issue #20, item 11). Walks every option of every subcommand.
void require_finite_numbers(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) -> std::string {
        const auto v = whole_number(text);  // not a number at all: the option's own conversion says so
        return v && !std::isfinite(*v) ? "expected a finite number, got " + text : "";
      },
      "");
  for (CLI::Option* o : app.get_options())
    if (o->get_type_name().rfind("FLOAT", 0) == 0) o->check(finite);  // the type name, then ":VALIDATOR" suffixes
  for (CLI::App* sub : app.get_subcommands({})) require_finite_numbers(*sub);
}

/// Refuses (usage_error) an output that names the same file as an input, or as another output.
void refuse_overwriting_inputs(const std::vector<std::pair<const char*, std::string>>& outputs,
                               const std::vector<std::pair<const char*, std::string>>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [oname, out] = outputs[i];
    if (out.empty()) continue;
    for (const auto& [iname, in] : inputs)
      if (!in.empty() && fs::exists(out, ec) && fs::equivalent(out, in, ec))
        throw usage_error(std::string(oname) + " " + out + " is also the input " + iname + "; refusing to overwrite it");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && fs::weakly_canonical(out, ec) == fs::weakly_canonical(outputs[j].second, ec))
        throw usage_error(std::string(oname) + " and " + outputs[j].first + " name the same file " + out);
  }
}

/// Range checks with messages that say what is expected (CLI11's NonNegativeNumber prints its range up to
/// 1.8e308 in full). Each refuses text that is not a number.
CLI::Validator number_check(const char* name, bool (*ok)(double), const char* expected) {
  return CLI::Validator(
      [ok, expected](std::string& text) -> std::string {
        const auto v = whole_number(text);
        if (!v) return "expected a number, got \"" + text + "\"";
        return ok(*v) ? "" : std::string("must be ") + expected + ", got " + text;
      },
      name);
}
const CLI::Validator nonnegative = number_check("NONNEGATIVE", [](double v) { return v >= 0; }, ">= 0");
const CLI::Validator positive = number_check("POSITIVE", [](double v) { return v > 0; }, "> 0");
const CLI::Validator probability = number_check("[0,1]", [](double v) { return v >= 0 && v <= 1; }, "a probability in [0, 1]");
const CLI::Validator at_least_one = number_check(">=1", [](double v) { return v >= 1; }, ">= 1");
}  // namespace wsan::cli
