// The friction-law registry: adding a law is one line here (name, doc, keys with defaults,
// factory) plus the law's own files.
#include <algorithm>

#include "quench/core/error.hpp"
#include "quench/model/friction.hpp"

namespace quench {

namespace {

// Paper's parameters (section 1 of docs/model.md) as defaults.
std::vector<LawParameter> paper_levels() {
  return {{"mu_s", 0.4, "static coefficient, > 0"},
          {"mu_m", 0.29, "minimum / limiting coefficient, 0 <= mu_m <= mu_s"},
          {"v_m", 0.2, "velocity scale, > 0"}};
}

double get(const std::map<std::string, double>& p, const std::string& key) { return p.at(key); }

std::vector<FrictionLawInfo> build_registry() {
  std::vector<FrictionLawInfo> laws;
  laws.push_back({"stribeck", "cubic Stribeck law (3), minimum mu_m at slip v_m", paper_levels(),
                  [](const std::map<std::string, double>& p) -> std::unique_ptr<FrictionLaw> {
                    return std::make_unique<StribeckLaw>(get(p, "mu_s"), get(p, "mu_m"), get(p, "v_m"));
                  }});
  laws.push_back({"decreasing", "exponentially decreasing law (4), mu_s at zero slip to mu_m", paper_levels(),
                  [](const std::map<std::string, double>& p) -> std::unique_ptr<FrictionLaw> {
                    return std::make_unique<DecreasingLaw>(get(p, "mu_s"), get(p, "mu_m"), get(p, "v_m"));
                  }});
  return laws;
}

}  // namespace

const std::vector<FrictionLawInfo>& friction_laws() {
  static const std::vector<FrictionLawInfo> laws = build_registry();
  return laws;
}

const FrictionLawInfo& friction_law_info(const std::string& name) {
  for (const auto& info : friction_laws())
    if (info.name == name) return info;
  std::string names;
  for (const auto& info : friction_laws()) names += (names.empty() ? "" : ", ") + info.name;
  throw InputError("law", "unknown friction law '" + name + "' (registered: " + names + ")");
}

std::unique_ptr<FrictionLaw> make_friction_law(const std::string& name, const std::map<std::string, double>& params) {
  const FrictionLawInfo& info = friction_law_info(name);
  std::map<std::string, double> full;
  for (const auto& d : info.defaults) full[d.name] = d.value;
  for (const auto& [key, value] : params) {
    require(full.count(key) == 1, key, "is not a parameter of the '" + name + "' law");
    full[key] = value;
  }
  return info.make(full);
}

}  // namespace quench
