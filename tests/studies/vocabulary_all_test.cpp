// One vocabulary (vocabulary.hpp): every enum of the library that reaches scenes, results or
// messages has a name table (the stepper-internal rk::FirstStage does not); each name maps
// back to its value, names and values are unique, and an unknown name is refused with the list.
#include <catch2/catch.hpp>

#include "quench/averaging/averaging.hpp"
#include "quench/simulate/basin.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/core/error.hpp"
#include "quench/simulate/floquet.hpp"
#include "quench/simulate/long_run.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/optimize/pareto.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/core/roots.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/simulate/runge_kutta.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/model/waveform.hpp"
#include "quench/model/waveform_constraints.hpp"
#include "vocabulary_check.hpp"

using namespace quench;
using quench::test::check_round_trip;

TEST_CASE("vocabulary: every library enum round-trips through its names", "[vocabulary]") {
  check_round_trip<AveragingMethod>("AveragingMethod");
  check_round_trip<BasinSampling>("BasinSampling");
  check_round_trip<CertificateKind>("CertificateKind");
  check_round_trip<CertificateTermination>("CertificateTermination");
  check_round_trip<ConstraintFamily>("ConstraintFamily");
  check_round_trip<CrossingTermination>("CrossingTermination");
  check_round_trip<FloquetTermination>("FloquetTermination");
  check_round_trip<GrowthRateTermination>("GrowthRateTermination");
  check_round_trip<LongRunState>("LongRunState");
  check_round_trip<LongRunTermination>("LongRunTermination");
  check_round_trip<NloptAlgorithm>("NloptAlgorithm");
  check_round_trip<Normalisation>("Normalisation");
  check_round_trip<ObjectiveKind>("ObjectiveKind");
  check_round_trip<OrbitKind>("OrbitKind");
  check_round_trip<ParetoMethod>("ParetoMethod");
  check_round_trip<Phase>("Phase");
  check_round_trip<QuadratureTermination>("QuadratureTermination");
  check_round_trip<IntegrationMethod>("IntegrationMethod");
  check_round_trip<RootTermination>("RootTermination");
  check_round_trip<SimEventKind>("SimEventKind");
  check_round_trip<SimTermination>("SimTermination");
  check_round_trip<SolverKind>("SolverKind");
  check_round_trip<StartKind>("StartKind");
  check_round_trip<Termination>("Termination");
  check_round_trip<WaveformKind>("WaveformKind");
}
