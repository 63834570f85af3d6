// The unit-peak square wave's G_max (pi/2) and the paper's Stribeck threshold a_T^L for it.
#include <cstdio>

#include "quench/core/gsl_errors.hpp"
#include "quench/averaging/thresholds.hpp"
#include "quench/model/waveform.hpp"

int main() {
  quench::use_gsl_status_codes();
  const quench::Waveform square = quench::Waveform::square();
  const quench::StribeckLaw law(0.4, 0.29, 0.2);
  const auto t = quench::stribeck_thresholds(law, square, quench::SystemParams{0.005, 1.0});
  std::printf("G_max %.17g a_T^L %.17g v_2^S %.17g\n", square.G_max(), t.aL, t.v2);
}
