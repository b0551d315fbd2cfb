#include "sim/base_station/base_station.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "model/base_station/motor_spool.h"
#include "sim/base_station/base_station_snapshot.h"

namespace vine::sim {

namespace bs = model::base_station;

namespace {

// Tolerances (CvodeTolerances defaults): rtol 1e-6 resolves the 4e5 Pa tank to 0.4 Pa and a
// 21 kPa body to 0.02 Pa, far below the regulators' ~70 Pa resolution (0.1 % of 69 kPa) and the
// 1 Pa the tests resolve; atol 0.1 Pa keeps near-atmospheric volumes (e-stop, empty actuators)
// accurate; 1 um on lengths and 1e-5 rad on the spool angle are far below one encoder count
// (2 pi / 600 = 0.01 rad). Measured cost at these values: bench/base_station_bench.cpp.
//
// Numerical limits (not physics): CVODE may take at most kMaxInternalSteps internal steps per
// advance() (a 1 ms step needs ~1; the default 500 is too few only for a caller that advances by
// whole seconds); at most kMaxEventsPerStep root returns per physics step (a mode chain such as
// taut -> slack -> stopped is 2-3; more means chattering, which is reported as an error).
constexpr long kMaxInternalSteps = 20000;
constexpr int kMaxEventsPerStep = 64;

// RAII owners of the SUNDIALS objects.
struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;

void check(int flag, const char* what) {
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
    const std::string text = name != nullptr ? name : std::to_string(flag);
    std::free(name);
    throw std::runtime_error(std::string("CVODE: ") + what + " failed with " + text);
  }
}

}  // namespace

struct BaseStation::Impl {
  bs::BaseStationPlant plant;
  bs::PlantInputs inputs;
  bs::PlantMode mode;
  bs::StateVector x{};
  double t = 0.0;
  BaseStationState state;
  long root_returns = 0;
  long reinits = 0;
  CvodeStats banked;  // counters accumulated before the last CVodeReInit
  ContextPtr ctx;
  VectorPtr y;
  VectorPtr abstol;
  MatrixPtr jac;
  LinSolPtr linsol;
  CvodePtr cvode;

  Impl(const bs::BaseStationParams& params, const BaseStationInit& init, const CvodeTolerances& tol)
      : plant(params) {
    const std::string problem = bs::validate(params);
    if (!problem.empty()) throw std::invalid_argument("BaseStationParams: " + problem);
    x = plant.initialState(init.length_m, init.p_tank_pa, init.p_volumes_pa);
    inputs.p_cmd_pa = init.p_volumes_pa;
    t = init.t0_s;
    mode.compressor_on = x[bs::kTank] < params.compressor.cut_out_pa;
    plant.updateMode(x, inputs, mode);

    SUNContext raw_ctx = nullptr;
    check(SUNContext_Create(nullptr, &raw_ctx), "SUNContext_Create");
    ctx.reset(raw_ctx);
    y.reset(N_VNew_Serial(bs::kStateSize, ctx.get()));
    abstol.reset(N_VNew_Serial(bs::kStateSize, ctx.get()));
    jac.reset(SUNDenseMatrix(bs::kStateSize, bs::kStateSize, ctx.get()));
    if (!y || !abstol || !jac) throw std::runtime_error("SUNDIALS: allocation failed");
    linsol.reset(SUNLinSol_Dense(y.get(), jac.get(), ctx.get()));
    cvode.reset(CVodeCreate(CV_BDF, ctx.get()));
    if (!linsol || !cvode) throw std::runtime_error("SUNDIALS: solver creation failed");

    sunrealtype* at = N_VGetArrayPointer(abstol.get());
    for (int i = 0; i < bs::kStateSize; ++i) at[i] = tol.atol_pa;
    at[bs::kLength] = tol.atol_m;
    at[bs::kPaidOut] = tol.atol_m;
    at[bs::kSpoolAngle] = tol.atol_rad;
    at[bs::kSpoolSpeed] = tol.atol_radps;
    at[bs::kMassIn] = tol.atol_kg;
    at[bs::kMassOut] = tol.atol_kg;

    storeState();
    check(CVodeInit(cvode.get(), &Impl::rhs, t, y.get()), "CVodeInit");
    check(CVodeSetUserData(cvode.get(), this), "CVodeSetUserData");
    check(CVodeSVtolerances(cvode.get(), tol.rtol, abstol.get()), "CVodeSVtolerances");
    check(CVodeSetLinearSolver(cvode.get(), linsol.get(), jac.get()), "CVodeSetLinearSolver");
    check(CVodeRootInit(cvode.get(), bs::BaseStationPlant::kRootCount, &Impl::roots), "CVodeRootInit");
    check(CVodeSetMaxNumSteps(cvode.get(), kMaxInternalSteps), "CVodeSetMaxNumSteps");
    refreshState();
  }

  void storeState() {
    sunrealtype* yy = N_VGetArrayPointer(y.get());
    for (int i = 0; i < bs::kStateSize; ++i) yy[i] = x[i];
  }
  void loadState() {
    const sunrealtype* yy = N_VGetArrayPointer(y.get());
    for (int i = 0; i < bs::kStateSize; ++i) x[i] = yy[i];
  }

  static bs::StateVector toState(N_Vector v) {
    bs::StateVector s{};
    const sunrealtype* p = N_VGetArrayPointer(v);
    for (int i = 0; i < bs::kStateSize; ++i) s[i] = p[i];
    return s;
  }

  static int rhs(sunrealtype, N_Vector yv, N_Vector ydot, void* user) {
    const auto* self = static_cast<const Impl*>(user);
    bs::StateVector dx{};
    self->plant.derivatives(toState(yv), self->inputs, self->mode, dx);
    sunrealtype* d = N_VGetArrayPointer(ydot);
    for (int i = 0; i < bs::kStateSize; ++i) d[i] = dx[i];
    return 0;
  }

  static int roots(sunrealtype, N_Vector yv, sunrealtype* gout, void* user) {
    const auto* self = static_cast<const Impl*>(user);
    std::array<double, bs::BaseStationPlant::kRootCount> g{};
    self->plant.rootFunctions(toState(yv), self->inputs, self->mode, g);
    for (int i = 0; i < bs::BaseStationPlant::kRootCount; ++i) gout[i] = g[i];
    return 0;
  }

  // Mode transitions at the current time; a change is a discontinuity: restart CVODE there.
  void applyTransitions() {
    if (plant.updateMode(x, inputs, mode)) reinit();
  }

  // CVodeReInit zeroes CVODE's counters: bank them first.
  void reinit() {
    banked = counters();
    storeState();
    check(CVodeReInit(cvode.get(), t, y.get()), "CVodeReInit");
    ++reinits;
  }

  CvodeStats counters() const {
    CvodeStats s = banked;
    void* mem = cvode.get();
    long v = 0;
    CVodeGetNumSteps(mem, &v);
    s.steps += v;
    CVodeGetNumRhsEvals(mem, &v);
    s.rhs_evals += v;
    CVodeGetNumErrTestFails(mem, &v);
    s.err_test_fails += v;
    CVodeGetNumNonlinSolvIters(mem, &v);
    s.nonlin_iters += v;
    CVodeGetNumJacEvals(mem, &v);
    s.jac_evals += v;
    s.root_returns = root_returns;
    s.reinits = reinits;
    return s;
  }

  // Continues from a snapshot: the counters resume from it, CVODE restarts at its state.
  void restoreFrom(const BaseStationSnapshot& s) {
    x = s.x;
    t = s.t_s;
    inputs = s.inputs;
    mode = s.mode;
    banked = s.stats;
    root_returns = s.stats.root_returns;
    reinits = s.stats.reinits;
    storeState();
    check(CVodeReInit(cvode.get(), t, y.get()), "CVodeReInit");
    ++reinits;
    refreshState();
  }

  void advance(double t_next) {
    if (!(t_next > t)) throw std::invalid_argument("BaseStation::advance: t_next must exceed the current time");
    applyTransitions();
    for (int events = 0; t < t_next; ++events) {
      if (events > kMaxEventsPerStep) throw std::runtime_error("BaseStation: too many mode events in one step");
      check(CVodeSetStopTime(cvode.get(), t_next), "CVodeSetStopTime");
      sunrealtype t_ret = t;
      const int flag = CVode(cvode.get(), t_next, y.get(), &t_ret, CV_NORMAL);
      check(flag, "CVode");
      t = flag == CV_TSTOP_RETURN ? t_next : t_ret;
      loadState();
      if (flag == CV_ROOT_RETURN) {
        ++root_returns;
        applyTransitions();
      }
    }
    refreshState();
  }

  void refreshState() {
    const bs::PlantOutputs o = plant.outputs(x, inputs, mode);
    BaseStationState& s = state;
    s.t_s = t;
    s.p_body_pa = o.p_volume_pa[0];
    s.p_act_pa = {o.p_volume_pa[1], o.p_volume_pa[2], o.p_volume_pa[3]};
    s.p_tank_pa = o.p_tank_pa;
    s.p_regulator_outlet_pa = o.p_node_pa;
    s.supply_flow_kgps = o.supply_flow_kgps;
    for (int k = 0; k < 4; ++k) s.p_setpoint_lagged_pa[k] = x[bs::kSetpoint0 + k];
    s.length_m = x[bs::kLength];
    s.growth_speed_mps = o.growth_speed_mps;
    s.slack_m = o.slack_m;
    s.tail_tension_n = o.tail_tension_n;
    s.motor_omega_radps = x[bs::kSpoolSpeed];
    s.spool_angle_rad = x[bs::kSpoolAngle];
    s.paid_out_m = x[bs::kPaidOut];
    s.spool_radius_m = o.spool_radius_m;
    s.tip_force_cap_n = o.tip_force_cap_n;
    s.effective_yield_pa = o.effective_yield_pa;
    s.taut = mode.taut;
    s.motion = mode.motion;
    s.compressor_on = mode.compressor_on;
    s.buckled = mode.buckled;
    s.compressor_flow_kgps = o.compressor_flow_kgps;
    s.leak_flow_kgps = o.leak_flow_kgps;
    s.outflow_kgps = o.outflow_kgps;
    s.mass_in_kg = x[bs::kMassIn];
    s.mass_out_kg = x[bs::kMassOut];
    s.stored_mass_kg = o.stored_mass_kg;
  }
};

BaseStation::BaseStation(const bs::BaseStationParams& params, const BaseStationInit& init,
                         const CvodeTolerances& tol)
    : impl_(std::make_unique<Impl>(params, init, tol)) {}
BaseStation::~BaseStation() = default;
BaseStation::BaseStation(BaseStation&&) noexcept = default;
BaseStation& BaseStation::operator=(BaseStation&&) noexcept = default;

void BaseStation::setCommands(const std::array<double, 4>& p_cmd_pa, double motor_u_v, bool solenoid_energised) {
  impl_->inputs.p_cmd_pa = p_cmd_pa;
  impl_->inputs.motor_u_v = motor_u_v;
  if (impl_->inputs.solenoid_energised != solenoid_energised) {
    // Valve switching: a real discontinuity of the flow paths.
    impl_->inputs.solenoid_energised = solenoid_energised;
    impl_->reinit();
  }
}

void BaseStation::prescribe(const bs::Prescription& prescription) {
  // The prescribed pressure is a linear ramp across each step, integrated exactly up to round-off; a
  // mismatch at the next step's start above this is a real jump of the input (a new log, a kink held
  // under CVODE's error control is not), and the state is moved onto it.
  constexpr double kProjectionTolerancePa = 1e-3;
  Impl& m = *impl_;
  bool moved = m.inputs.prescribed.drive != prescription.drive;
  for (std::size_t v = 0; v < 4; ++v) {
    if (!prescription.pressure[v]) continue;
    const double p = prescription.p_start_pa[v];
    const int vol = bs::kVolume0 + static_cast<int>(v);
    const int node = bs::kNode0 + static_cast<int>(v);
    if (std::abs(m.x[vol] - p) > kProjectionTolerancePa || std::abs(m.x[node] - p) > kProjectionTolerancePa) {
      m.x[vol] = p;
      m.x[node] = p;
      moved = true;
    }
  }
  m.inputs.prescribed = prescription;
  if (!moved) return;
  m.reinit();
  m.refreshState();
}

void BaseStation::advance(double t_next_s, const BodyFeedback& fb) {
  bs::PlantInputs& in = impl_->inputs;
  in.turning_angle_rad = fb.turning_angle_rad;
  in.tip_contact_n = fb.tip_contact_force_n;
  in.tip_blocked = fb.tip_blocked;
  in.curvature_per_m = fb.curvature_per_m;
  impl_->advance(t_next_s);
}

const BaseStationState& BaseStation::state() const { return impl_->state; }

std::int64_t BaseStation::encoderCount() const {
  return bs::encoderCount(impl_->plant.params().motor, impl_->x[bs::kSpoolAngle]);
}

CvodeStats BaseStation::stats() const { return impl_->counters(); }

const bs::BaseStationPlant& BaseStation::plant() const { return impl_->plant; }

BaseStationSnapshot BaseStation::capture() {
  const BaseStationSnapshot s{impl_->x, impl_->t, impl_->inputs, impl_->mode, impl_->counters()};
  impl_->restoreFrom(s);
  return s;
}

void BaseStation::restore(const BaseStationSnapshot& snapshot) { impl_->restoreFrom(snapshot); }

}  // namespace vine::sim
