#pragma once
// Embedded explicit Runge–Kutta pairs with dense output, for small systems y' = f(t, y) with
// y a std::array<double, N>:
//   Dopri5: Dormand–Prince 5(4), 7 stages (FSAL), Hairer's/Shampine's 4th-order dense output;
//   Dop853: Dormand–Prince 8(5,3), 12 stages (FSAL), 7th-order dense output from 3 extra stages
//           (only computed when asked for).
// Coefficients are those of Hairer, Nørsett & Wanner, "Solving ODEs I" (2nd ed., 1993) and of
// their codes dopri5.f / dop853.f; tests/simulate/runge_kutta_test.cpp checks the order conditions of
// every tableau, so a mistyped digit cannot pass.
//
// Written here rather than taken from a library because the simulated system has 2 states (plus
// 3 work integrals): a library stepper's per-step overhead (allocation, virtual dispatch, generic
// norms) would dominate, and the event location needs the dense polynomial's coefficients, which
// libraries such as GSL's odeiv2 do not expose.
//
// A forcing with jumps is the right-hand side's business: the simulator evaluates it on the smooth
// piece a step lies on (waveform_breaks.hpp), so the steppers need no side offsets.
#include <array>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>

#include "quench/core/vocabulary.hpp"

namespace quench {

namespace rk {

/// Offsets (time units, ≥ 0, ≪ h) of the stages at c = 0 and c = 1 into the step: nonzero where
/// the step starts or ends on a jump of f in t, so rounding of t cannot put them on the wrong side.
/// Where a step's first stage k1 = f(t, y) comes from.
enum class FirstStage {
  evaluate,   ///< evaluate f
  keep,       ///< the last step started at the same (t, y) (a retry after rejection)
  from_last,  ///< the last accepted step ended at (t, y): first same as last
};

/// Dense output over one step, θ = (t − t0)/h ∈ [0, 1], in Hairer's nested form
///   y_i(θ) = r[0] + θ(r[1] + (1−θ)(r[2] + θ(r[3] + (1−θ)(…))))   (factors alternate θ, 1−θ),
/// a polynomial of degree M − 1 per component.
template <std::size_t N, std::size_t M>
struct DensePolynomial {
  std::array<std::array<double, N>, M> r{};
  static constexpr std::size_t degree = M - 1;
  double component(std::size_t i, double theta) const {
    const double t1 = 1.0 - theta;
    double v = r[M - 1][i];
    for (std::size_t level = M - 1; level-- > 0;) v = r[level][i] + (level % 2 == 0 ? theta : t1) * v;
    return v;
  }
  std::array<double, N> at(double theta) const {
    std::array<double, N> out;
    for (std::size_t i = 0; i < N; ++i) out[i] = component(i, theta);
    return out;
  }
  /// Component i in the power basis: y_i(θ) = Σ_k p[k] θ^k.
  std::array<double, M> power_coefficients(std::size_t i) const {
    std::array<double, M> q{};  // running polynomial, built from the inside out
    q[0] = r[M - 1][i];
    for (std::size_t level = M - 1, deg = 0; level-- > 0; ++deg) {
      if (level % 2 == 0) {  // q ← θ q
        for (std::size_t k = deg + 1; k > 0; --k) q[k] = q[k - 1];
        q[0] = 0.0;
      } else {  // q ← (1 − θ) q
        for (std::size_t k = deg + 1; k > 0; --k) q[k] -= q[k - 1];
      }
      q[0] += r[level][i];
    }
    return q;
  }
};

/// How a pair's embedded error estimate becomes one number: the largest scaled component (DOPRI5,
/// as dopri5.f's successors in most libraries), or the scaled RMS norm (DOP853, as dop853.f).
enum class ErrorNorm { max, rms };

/// Butcher tableau of Dormand–Prince 5(4): 7 stages, row 6 is the solution weights b (stage 6 =
/// f(t + h, y1), first same as last); `e` are the weights of b − b̂ (b̂ of order 4) and `d` the
/// weights of Shampine's 4th-order dense output, which needs no extra stages.
struct Dopri5Tableau {
  static constexpr std::size_t fsal = 6;          ///< the stage f(t + h, y1)
  static constexpr std::size_t all_stages = 7;    ///< including the dense output's extra stages
  static constexpr std::size_t error_stages = 7;  ///< stages the error weights run over
  static constexpr ErrorNorm norm = ErrorNorm::max;
  static constexpr int order = 5;        ///< of the propagated solution
  static constexpr int error_order = 4;  ///< step-size exponent 1/(error_order + 1)
  static constexpr std::array<double, 7> c{0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
  static constexpr std::array<std::array<double, 7>, 7> a{{
      {},
      {1.0 / 5},
      {3.0 / 40, 9.0 / 40},
      {44.0 / 45, -56.0 / 15, 32.0 / 9},
      {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
      {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
      {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
  }};
  static constexpr std::array<double, 7> e{71.0 / 57600,  0.0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200,
                                           22.0 / 525, -1.0 / 40};
  static constexpr std::array<std::array<double, 7>, 1> d{{{-12715105075.0 / 11282082432, 0.0,
                                                            87487479700.0 / 32700410799, -10690763975.0 / 1880347072,
                                                            701980252875.0 / 199316789632, -1453857185.0 / 822651844,
                                                            69997945.0 / 29380423}}};
};

/// Butcher tableau of DOP853 including the 3 extra stages of its dense output (rows 13–15);
/// row 12 is the solution weights b (stage 12 = f(t + h, y1)). The error norm is the 5th-order
/// embedded estimate alone, err = h·‖e‖ in the scaled RMS norm. dop853.f combines it with the
/// 3rd-order one, err = h·‖e5‖²/√(n(‖e5‖² + 0.01‖e3‖²)), which behaves like an 8th-order
/// estimate but is not tolerance-proportional on friction runs: on the Fig. 11 run its final
/// error jumped between 3e-11 and 2.4e-8 over rel_tol 1e-11 … 1e-9, while the 5th-order estimate
/// alone falls steadily with rel_tol and reached a quarter of the error at the same cost
/// (docs/guide/benchmarks.md). The 5th-order estimate bounds the propagated 8th-order solution's
/// error from above, so rel_tol reads conservatively.
struct Dop853Tableau {
  static constexpr std::size_t fsal = 12;
  static constexpr std::size_t all_stages = 16;
  static constexpr std::size_t error_stages = 12;
  static constexpr ErrorNorm norm = ErrorNorm::rms;
  static constexpr int order = 8;
  static constexpr int error_order = 5;  ///< of the 5th-order estimate: step-size exponent 1/6
  static constexpr std::array<double, 16> c{0.0,
                                            0.526001519587677318785587544488e-01,
                                            0.789002279381515978178381316732e-01,
                                            0.118350341907227396726757197510,
                                            0.281649658092772603273242802490,
                                            0.333333333333333333333333333333,
                                            0.25,
                                            0.307692307692307692307692307692,
                                            0.651282051282051282051282051282,
                                            0.6,
                                            0.857142857142857142857142857142,
                                            1.0,
                                            1.0,
                                            0.1,
                                            0.2,
                                            0.777777777777777777777777777778};
  static constexpr std::array<std::array<double, 16>, 16> a = [] {
    std::array<std::array<double, 16>, 16> A{};
    A[1][0] = 5.26001519587677318785587544488e-2;
    A[2][0] = 1.97250569845378994544595329183e-2;
    A[2][1] = 5.91751709536136983633785987549e-2;
    A[3][0] = 2.95875854768068491816892993775e-2;
    A[3][2] = 8.87627564304205475450678981324e-2;
    A[4][0] = 2.41365134159266685502369798665e-1;
    A[4][2] = -8.84549479328286085344864962717e-1;
    A[4][3] = 9.24834003261792003115737966543e-1;
    A[5][0] = 3.7037037037037037037037037037e-2;
    A[5][3] = 1.70828608729473871279604482173e-1;
    A[5][4] = 1.25467687566822425016691814123e-1;
    A[6][0] = 3.7109375e-2;
    A[6][3] = 1.70252211019544039314978060272e-1;
    A[6][4] = 6.02165389804559606850219397283e-2;
    A[6][5] = -1.7578125e-2;
    A[7][0] = 3.70920001185047927108779319836e-2;
    A[7][3] = 1.70383925712239993810214054705e-1;
    A[7][4] = 1.07262030446373284651809199168e-1;
    A[7][5] = -1.53194377486244017527936158236e-2;
    A[7][6] = 8.27378916381402288758473766002e-3;
    A[8][0] = 6.24110958716075717114429577812e-1;
    A[8][3] = -3.36089262944694129406857109825;
    A[8][4] = -8.68219346841726006818189891453e-1;
    A[8][5] = 2.75920996994467083049415600797e1;
    A[8][6] = 2.01540675504778934086186788979e1;
    A[8][7] = -4.34898841810699588477366255144e1;
    A[9][0] = 4.77662536438264365890433908527e-1;
    A[9][3] = -2.48811461997166764192642586468;
    A[9][4] = -5.90290826836842996371446475743e-1;
    A[9][5] = 2.12300514481811942347288949897e1;
    A[9][6] = 1.52792336328824235832596922938e1;
    A[9][7] = -3.32882109689848629194453265587e1;
    A[9][8] = -2.03312017085086261358222928593e-2;
    A[10][0] = -9.3714243008598732571704021658e-1;
    A[10][3] = 5.18637242884406370830023853209;
    A[10][4] = 1.09143734899672957818500254654;
    A[10][5] = -8.14978701074692612513997267357;
    A[10][6] = -1.85200656599969598641566180701e1;
    A[10][7] = 2.27394870993505042818970056734e1;
    A[10][8] = 2.49360555267965238987089396762;
    A[10][9] = -3.0467644718982195003823669022;
    A[11][0] = 2.27331014751653820792359768449;
    A[11][3] = -1.05344954667372501984066689879e1;
    A[11][4] = -2.00087205822486249909675718444;
    A[11][5] = -1.79589318631187989172765950534e1;
    A[11][6] = 2.79488845294199600508499808837e1;
    A[11][7] = -2.85899827713502369474065508674;
    A[11][8] = -8.87285693353062954433549289258;
    A[11][9] = 1.23605671757943030647266201528e1;
    A[11][10] = 6.43392746015763530355970484046e-1;
    A[12][0] = 5.42937341165687622380535766363e-2;
    A[12][5] = 4.45031289275240888144113950566;
    A[12][6] = 1.89151789931450038304281599044;
    A[12][7] = -5.8012039600105847814672114227;
    A[12][8] = 3.1116436695781989440891606237e-1;
    A[12][9] = -1.52160949662516078556178806805e-1;
    A[12][10] = 2.01365400804030348374776537501e-1;
    A[12][11] = 4.47106157277725905176885569043e-2;
    A[13][0] = 5.61675022830479523392909219681e-2;
    A[13][6] = 2.53500210216624811088794765333e-1;
    A[13][7] = -2.46239037470802489917441475441e-1;
    A[13][8] = -1.24191423263816360469010140626e-1;
    A[13][9] = 1.5329179827876569731206322685e-1;
    A[13][10] = 8.20105229563468988491666602057e-3;
    A[13][11] = 7.56789766054569976138603589584e-3;
    A[13][12] = -8.298e-3;
    A[14][0] = 3.18346481635021405060768473261e-2;
    A[14][5] = 2.83009096723667755288322961402e-2;
    A[14][6] = 5.35419883074385676223797384372e-2;
    A[14][7] = -5.49237485713909884646569340306e-2;
    A[14][10] = -1.08347328697249322858509316994e-4;
    A[14][11] = 3.82571090835658412954920192323e-4;
    A[14][12] = -3.40465008687404560802977114492e-4;
    A[14][13] = 1.41312443674632500278074618366e-1;
    A[15][0] = -4.28896301583791923408573538692e-1;
    A[15][5] = -4.69762141536116384314449447206;
    A[15][6] = 7.68342119606259904184240953878;
    A[15][7] = 4.06898981839711007970213554331;
    A[15][8] = 3.56727187455281109270669543021e-1;
    A[15][12] = -1.39902416515901462129418009734e-3;
    A[15][13] = 2.9475147891527723389556272149;
    A[15][14] = -9.15095847217987001081870187138;
    return A;
  }();
  /// 5th-order error estimator weights (over stages 0–11).
  static constexpr std::array<double, 12> e{0.1312004499419488073250102996e-1, 0.0, 0.0, 0.0, 0.0,
                                             -0.1225156446376204440720569753e1, -0.4957589496572501915214079952,
                                             0.1664377182454986536961530415e1, -0.3503288487499736816886487290,
                                             0.3341791187130174790297318841, 0.8192320648511571246570742613e-1,
                                             -0.2235530786388629525884427845e-1};
  /// Dense-output weights of the 4 higher coefficients (over all 16 stages).
  static constexpr std::array<std::array<double, 16>, 4> d = [] {
    std::array<std::array<double, 16>, 4> D{};
    D[0] = {-0.84289382761090128651353491142e1, 0, 0, 0, 0, 0.56671495351937776962531783590,
            -0.30689499459498916912797304727e1, 0.23846676565120698287728149680e1, 0.21170345824450282767155149946e1,
            -0.87139158377797299206789907490, 0.22404374302607882758541771650e1, 0.63157877876946881815570249290,
            -0.88990336451333310820698117400e-1, 0.18148505520854727256656404962e2, -0.91946323924783554000451984436e1,
            -0.44360363875948939664310572000e1};
    D[1] = {0.10427508642579134603413151009e2, 0, 0, 0, 0, 0.24228349177525818288430175319e3,
            0.16520045171727028198505394887e3, -0.37454675472269020279518312152e3, -0.22113666853125306036270938578e2,
            0.77334326684722638389603898808e1, -0.30674084731089398182061213626e2, -0.93321305264302278729567221706e1,
            0.15697238121770843886131091075e2, -0.31139403219565177677282850411e2, -0.93529243588444783865713862664e1,
            0.35816841486394083752465898540e2};
    D[2] = {0.19985053242002433820987653617e2, 0, 0, 0, 0, -0.38703730874935176555105901742e3,
            -0.18917813819516756882830838328e3, 0.52780815920542364900561016686e3, -0.11573902539959630126141871134e2,
            0.68812326946963000169666922661e1, -0.10006050966910838403183860980e1, 0.77771377980534432092869265740,
            -0.27782057523535084065932004339e1, -0.60196695231264120758267380846e2, 0.84320405506677161018159903784e2,
            0.11992291136182789328035130030e2};
    D[3] = {-0.25693933462703749003312586129e2, 0, 0, 0, 0, -0.15418974869023643374053993627e3,
            -0.23152937917604549567536039109e3, 0.35763911791061412378285349910e3, 0.93405324183624310003907691704e2,
            -0.37458323136451633156875139351e2, 0.10409964950896230045147246184e3, 0.29840293426660503123344363579e2,
            -0.43533456590011143754432175058e2, 0.96324553959188282948394950600e2, -0.39177261675615439165231486172e2,
            -0.14972683625798562581422125276e3};
    return D;
  }();
};

/// An embedded explicit Runge–Kutta pair with dense output, from its tableau `Tab` (Dopri5Tableau,
/// Dop853Tableau): the error norm runs over the first `Controlled` components of y, and a step is
/// accepted when it is ≤ 1. The stage sums are unrolled at compile time with the tableau's zero
/// weights dropped, so one body serves every pair at the speed of a hand-written one.
template <class Tab, std::size_t N, std::size_t Controlled = N>
class ExplicitRk {
 public:
  using Vec = std::array<double, N>;
  using T = Tab;
  static constexpr std::size_t fsal = T::fsal;
  using Dense = DensePolynomial<N, 4 + std::tuple_size_v<decltype(T::d)>>;
  static constexpr int order = T::order;
  static constexpr int error_order = T::error_order;
  static constexpr bool dense_needs_evaluations = T::all_stages > fsal + 1;  ///< extra evaluations of f

  /// One trial step from (t, y) of size h; `first` says where k1 = f(t, y) comes from.
  /// Returns the error norm.
  template <class F>
  double step(const F& f, double t, const Vec& y, double h, double rtol, double atol, FirstStage first, Vec& y1) {
    if (first == FirstStage::evaluate) f(t, y, k_[0]);
    else if (first == FirstStage::from_last) k_[0] = k_[fsal];
    stages<1, fsal>(f, t, y, h);
    const double h_last = h * T::a[fsal][fsal - 1];
    for (std::size_t i = 0; i < N; ++i)  // the newest stage last (see stage())
      y1[i] = (y[i] + h * weighted<0, fsal, fsal - 1>(i)) + h_last * k_[fsal - 1][i];
    f(t + h, y1, k_[fsal]);
    y0_ = y;
    y1_ = y1;
    t_ = t;
    h_ = h;
    return error_norm(y, y1, h, rtol, atol);
  }
  /// f at the end of the last step (the next step's k1).
  const Vec& last_derivative() const { return k_[fsal]; }

  /// The cubic Hermite interpolant of the last step (its ends and end slopes; no evaluations).
  /// The dense output is this cubic plus θ²(1−θ)² times the polynomial of r[4…].
  DensePolynomial<N, 4> hermite() const {
    DensePolynomial<N, 4> out;
    for (std::size_t i = 0; i < N; ++i) {
      const double diff = y1_[i] - y0_[i], bspl = h_ * k_[0][i] - diff;
      out.r[0][i] = y0_[i];
      out.r[1][i] = diff;
      out.r[2][i] = bspl;
      out.r[3][i] = diff - h_ * k_[fsal][i] - bspl;
    }
    return out;
  }

  /// Dense output over the last step (dense_needs_evaluations: the extra stages first).
  template <class F>
  Dense dense(const F& f) {
    if constexpr (dense_needs_evaluations) stages<fsal + 1, T::all_stages>(f, t_, y0_, h_);
    Dense out;
    const DensePolynomial<N, 4> cubic = hermite();
    for (std::size_t level = 0; level < 4; ++level) out.r[level] = cubic.r[level];
    fill_dense_rows(out, std::make_index_sequence<std::tuple_size_v<decltype(T::d)>>{});
    return out;
  }

 private:
  template <std::size_t... Row>
  [[gnu::always_inline]] void fill_dense_rows(Dense& out, std::index_sequence<Row...>) const {
    for (std::size_t i = 0; i < N; ++i) ((out.r[4 + Row][i] = h_ * weighted<1, Row, T::all_stages>(i)), ...);
  }
  double error_norm(const Vec& y, const Vec& y1, double h, double rtol, double atol) const {
    double acc = 0.0;
    for (std::size_t i = 0; i < Controlled; ++i) {
      const double sc = atol + rtol * std::max(std::abs(y[i]), std::abs(y1[i]));
      const double e = weighted<2, 0, T::error_stages>(i);
      if constexpr (T::norm == ErrorNorm::max) acc = std::max(acc, std::abs(h * e) / sc);
      else acc += (e / sc) * (e / sc);
    }
    if constexpr (T::norm == ErrorNorm::max) return acc;
    else return std::abs(h) * std::sqrt(acc / static_cast<double>(Controlled));
  }
  // Σ_j w_j k_j[i] over the first Count stages for one row of a table (0: a, 1: d, 2: e),
  // unrolled at compile time with the zero weights of the sparse tableau dropped (IEEE rules
  // forbid the compiler to drop 0·k itself).
  static constexpr double weight(int table, std::size_t row, std::size_t j) {
    return table == 0 ? T::a[row][j] : table == 1 ? T::d[row][j] : T::e[j];
  }
  template <int Table, std::size_t Row, std::size_t J>
  [[gnu::always_inline]] void add(double& acc, std::size_t i) const {
    constexpr double w = weight(Table, Row, J);
    if constexpr (w != 0.0) acc += w * k_[J][i];
  }
  template <int Table, std::size_t Row, std::size_t Count>
  [[gnu::always_inline]] double weighted(std::size_t i) const {
    return [&]<std::size_t... J>(std::index_sequence<J...>) [[gnu::always_inline]] {
      double acc = 0.0;
      (add<Table, Row, J>(acc, i), ...);
      return acc;
    }(std::make_index_sequence<Count>{});
  }
  // A run is a chain of dependent stages, and its time is that chain's latency: the newest
  // stage's term is added last, pre-scaled by h, so one multiply-add separates a stage from the
  // next (the other terms are summed while the newest stage is being evaluated).
  template <std::size_t S, class F>
  [[gnu::always_inline]] void stage(const F& f, double t, const Vec& y, double h) {
    static_assert(T::a[S][S - 1] != 0.0, "every stage of the tableau uses the one before it");
    const double h_last = h * T::a[S][S - 1];
    Vec z;
    for (std::size_t i = 0; i < N; ++i) z[i] = (y[i] + h * weighted<0, S, S - 1>(i)) + h_last * k_[S - 1][i];
    if constexpr (T::c[S] == 1.0) f(t + h, z, k_[S]);
    else f(t + T::c[S] * h, z, k_[S]);
  }
  template <std::size_t First, std::size_t Last, class F>
  void stages(const F& f, double t, const Vec& y, double h) {
    [&]<std::size_t... S>(std::index_sequence<S...>) [[gnu::always_inline]] {
      (stage<First + S>(f, t, y, h), ...);
    }(std::make_index_sequence<Last - First>{});
  }

  std::array<Vec, T::all_stages> k_{};
  Vec y0_{}, y1_{};
  double t_ = 0.0, h_ = 0.0;
};

/// Dormand–Prince 5(4), 7 stages (FSAL), max-norm error, 4th-order dense output.
template <std::size_t N, std::size_t Controlled = N>
using Dopri5 = ExplicitRk<Dopri5Tableau, N, Controlled>;
/// Dormand–Prince 8(5,3), 12 stages (FSAL), RMS-norm 5th-order error, 7th-order dense output.
template <std::size_t N, std::size_t Controlled = N>
using Dop853 = ExplicitRk<Dop853Tableau, N, Controlled>;

}  // namespace rk
}  // namespace quench
