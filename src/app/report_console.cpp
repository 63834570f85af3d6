#include <cmath>
#include <cstdio>
#include <sstream>
#include <variant>

#include "app/scene_sections.hpp"
#include "app/reports.hpp"

namespace quench::app {

namespace {
std::string g6(double x) { return text_number(x, 6); }
}  // namespace

std::string console_summary(const SceneResults& r) {
  std::ostringstream os;
  const Scene& s = r.scene;
  os << "scene " << s.name << (s.title.empty() ? "" : ": " + s.title) << "\n";
  os << "  system zeta = " << g6(s.system.zeta) << ", F = " << g6(s.system.F) << "; friction " << s.friction.law;
  for (const auto& p : s.friction.parameters) os << " " << p.name << " = " << g6(p.value);
  os << "\n  computed: ";
  const auto sections = output_sections(s);
  for (std::size_t i = 0; i < sections.size(); ++i) os << (i ? ", " : "") << sections[i];
  os << " (" << fixed_text(2, r.seconds) << " s)\n";

  for (const auto& m : section_modules()) os << m.console(r);
  os << notices_console(r.notices);
  return os.str();
}

std::string notices_console(const Notices& n) {
  std::ostringstream os;
  if (!n.warnings.empty()) {
    os << "\nwarnings (" << n.warnings.size() << ")\n";
    for (const auto& w : n.warnings) os << "  " << w.key << ": " << w.message << "\n";
  }
  if (!n.incomplete.empty()) {
    os << "\nINCOMPLETE (" << n.incomplete.size() << "): these parts are not a complete answer\n";
    for (const auto& w : n.incomplete) os << "  " << w.key << ": " << w.message << "\n";
  }
  return os.str();
}

std::string friction_table(const SceneResults& r) {
  std::ostringstream os;
  if (!r.friction_curves) return {};
  for (const auto& c : r.friction_curves->curves) {
    os << "# " << c.waveform << ", a_T = " << g6(c.a_T) << ", law " << r.scene.friction.law << " (kernel " << c.kernel
       << ")\n"
       << pad("v", 16) << pad("mu_bar", 22) << "slope\n";
    for (const auto& p : c.points)
      os << pad(fixed_text(6, p.v), 16) << pad(p.defined ? general_text(15, p.mu_bar) : "set-valued", 22)
         << (!p.defined ? "-" : p.singular ? "singular (|v| = a_T G_max)" : general_text(15, p.slope)) << "\n";
  }
  return os.str();
}

}  // namespace quench::app
