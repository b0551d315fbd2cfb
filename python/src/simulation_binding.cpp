#include "python/src/simulation_binding.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <string>

#include "python/src/input_error.h"
#include "python/src/json_convert.h"
#include "python/src/operator_args.h"
#include "python/src/simulation.h"

namespace vine::python {
namespace py = pybind11;

namespace {

py::array_t<double> vector3(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  auto r = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < 3; ++i) r(i) = v[i];
  return a;
}

py::dict stationDict(const sim::BaseStationState& s, std::int64_t encoder_count) {
  py::dict d;
  d["t_s"] = s.t_s;
  d["p_body_pa"] = s.p_body_pa;
  d["p_act_pa"] = s.p_act_pa;
  d["p_tank_pa"] = s.p_tank_pa;
  d["p_regulator_outlet_pa"] = s.p_regulator_outlet_pa;
  d["supply_flow_kgps"] = s.supply_flow_kgps;
  d["p_setpoint_lagged_pa"] = s.p_setpoint_lagged_pa;
  d["length_m"] = s.length_m;
  d["growth_speed_mps"] = s.growth_speed_mps;
  d["slack_m"] = s.slack_m;
  d["tail_tension_n"] = s.tail_tension_n;
  d["motor_omega_radps"] = s.motor_omega_radps;
  d["spool_angle_rad"] = s.spool_angle_rad;
  d["paid_out_m"] = s.paid_out_m;
  d["spool_radius_m"] = s.spool_radius_m;
  d["tip_force_cap_n"] = s.tip_force_cap_n;
  d["effective_yield_pa"] = s.effective_yield_pa;
  d["taut"] = s.taut;
  d["motion"] = s.motion;
  d["compressor_on"] = s.compressor_on;
  d["buckled"] = s.buckled;
  d["compressor_flow_kgps"] = s.compressor_flow_kgps;
  d["leak_flow_kgps"] = s.leak_flow_kgps;
  d["outflow_kgps"] = s.outflow_kgps;
  d["mass_in_kg"] = s.mass_in_kg;
  d["mass_out_kg"] = s.mass_out_kg;
  d["stored_mass_kg"] = s.stored_mass_kg;
  d["encoder_count"] = encoder_count;
  return d;
}

py::dict commandDict(const controller::ControllerOutput& c, const sim::CommandOverride& o) {
  py::dict d;
  d["p_body_pa"] = c.p_cmd_body_pa;
  d["p_act_pa"] = c.p_cmd_act_pa;
  d["motor_v"] = c.motor_u_v;
  py::list bypassed;
  if (o.p_body_pa) bypassed.append("p_body_pa");
  for (int i = 0; i < 3; ++i) {
    if (o.p_act_pa[static_cast<std::size_t>(i)]) bypassed.append(fmt::format("p_act_pa[{}]", i));
  }
  if (o.motor_u_v) bypassed.append("motor_v");
  d["bypassed"] = bypassed;
  d["omega_d_radps"] = c.omega_d_radps;
  d["omega_est_radps"] = c.omega_est_radps;
  d["kappa_per_m"] = c.kappa_per_m;
  d["phi_rad"] = c.phi_rad;
  d["x_des_m"] = c.x_des_m;
  d["y_des_m"] = c.y_des_m;
  d["backdrive_active"] = c.backdrive_active;
  d["estop_active"] = c.estop_active;
  d["steering_feasible"] = c.steering_feasible;
  d["steering_limited"] = c.steering_limited;
  d["pi_integral_rad"] = c.pi_integral_rad;
  return d;
}

py::dict readingsDict(const controller::ControllerInput& r) {
  py::dict d;
  d["r_p"] = r.r_p;
  d["r_m"] = r.r_m;
  d["direction"] = r.direction;
  d["quaternion"] = py::make_tuple(r.q_w, r.q_x, r.q_y, r.q_z);
  d["estop"] = r.estop;
  d["encoder_count"] = r.encoder_count;
  return d;
}

py::dict contactsDict(const std::vector<sim::BodyContact>& contacts) {
  const auto k = static_cast<py::ssize_t>(contacts.size());
  py::array_t<int> piece(k), other_piece(k), other_dynamic(k);
  py::array_t<double> point({k, py::ssize_t{3}}), normal({k, py::ssize_t{3}}), force({k, py::ssize_t{3}});
  py::array_t<double> normal_force(k), depth(k);
  auto pc = piece.mutable_unchecked<1>();
  auto op = other_piece.mutable_unchecked<1>();
  auto od = other_dynamic.mutable_unchecked<1>();
  auto pt = point.mutable_unchecked<2>();
  auto nm = normal.mutable_unchecked<2>();
  auto fo = force.mutable_unchecked<2>();
  auto nf = normal_force.mutable_unchecked<1>();
  auto dp = depth.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < k; ++i) {
    const sim::BodyContact& c = contacts[static_cast<std::size_t>(i)];
    pc(i) = c.piece;
    op(i) = c.other_piece;
    od(i) = c.other_dynamic;
    for (py::ssize_t j = 0; j < 3; ++j) {
      pt(i, j) = c.point_m[j];
      nm(i, j) = c.normal[j];
      fo(i, j) = c.force_n[j];
    }
    nf(i) = c.normal_force_n;
    dp(i) = c.depth_m;
  }
  py::dict d;
  d["piece"] = piece;
  d["other_piece"] = other_piece;
  d["other_dynamic"] = other_dynamic;
  d["point_m"] = point;
  d["normal"] = normal;
  d["normal_force_n"] = normal_force;
  d["force_n"] = force;
  d["depth_m"] = depth;
  return d;
}

std::unique_ptr<Simulation> makeSimulation(std::shared_ptr<scenes::Scene> scene, const py::object& duration_s) {
  double duration = 0.0;
  if (!duration_s.is_none()) {
    duration = duration_s.cast<double>();
    if (!(duration > 0.0) || !std::isfinite(duration)) throw std::invalid_argument("duration_s must be > 0 s");
  }
  const std::string file = scene->source_path;
  try {
    return std::make_unique<Simulation>(std::move(scene), duration);
  } catch (const std::invalid_argument& e) {
    // The CLI reports a scene sim/ cannot build as bad input at the scene file.
    throw InputFailure({scenes::Diagnostic{file, 1, 1, e.what()}});
  }
}

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

constexpr const char* kSimulationDoc =
    "One run of a scene: the CLI's `vinesim run` with the loop in Python's hands.\n\n"
    "Simulation(scene, duration_s=None): duration_s replaces the scene's duration, like\n"
    "--duration. The scene's teleop drives the operator until set_operator() is called.\n"
    "Units SI throughout (m, s, kg, N, Pa gauge, rad, V). step() and run() release the\n"
    "GIL, so Simulations in separate threads run in parallel.";

}  // namespace

void bindSimulation(py::module_& m) {
  py::register_exception<SimulationFailure>(m, "SimulationError", PyExc_RuntimeError);

  py::class_<CapturedRun>(m, "State",
                          "A captured run (Simulation.capture): restore it into a Simulation of the same scene to\n"
                          "continue bit-identically.")
      .def_property_readonly("time_s", [](const CapturedRun& c) { return c.time_s; }, "Simulated time [s].")
      .def_property_readonly("steps", [](const CapturedRun& c) { return c.steps; }, "Physics steps taken.")
      .def_property_readonly("scene", [](const CapturedRun& c) { return c.scene_identity; },
                             "The scene it belongs to (file, name, overrides).")
      .def("__repr__", [](const CapturedRun& c) {
        return fmt::format("<vinesim.State at t = {} s ({} steps) of {}>", c.time_s, c.steps, c.scene_identity);
      });

  py::class_<Simulation>(m, "Simulation", kSimulationDoc)
      .def(py::init(&makeSimulation), py::arg("scene"), py::arg("duration_s") = py::none())
      .def("step", [](Simulation& s, std::int64_t n) {
            if (n < 0) throw std::invalid_argument("n must be >= 0");
            sim::RunStatus status;
            {
              py::gil_scoped_release release;
              status = s.step(n);
            }
            return std::string(sim::runStatusName(status));
          }, py::arg("n") = 1,
          "Advances n physics steps (fewer if the run ends); returns the status ('running' while it\n"
          "goes on, else the summary's status). Releases the GIL.")
      .def("run", [](Simulation& s, const py::object& until_s) {
            std::optional<std::int64_t> until;
            if (!until_s.is_none()) {
              const double t = until_s.cast<double>();
              if (!(t >= 0.0) || !std::isfinite(t)) throw std::invalid_argument("until_s must be >= 0 s");
              until = std::llround(t / s.physicsStep());
            }
            {
              py::gil_scoped_release release;
              s.run(until);
            }
            return jsonTextToPython(s.summaryJson(VINESIM_VERSION));
          }, py::arg("until_s") = py::none(),
          "Runs to the end (or until simulated time until_s [s], rounded to a physics step) and\n"
          "returns the summary: the dict summary.json holds for the same run, state_hash included\n"
          "('incomplete': True while the run has not ended). Releases the GIL.")
      .def("summary", [](Simulation& s) { return jsonTextToPython(s.summaryJson(VINESIM_VERSION)); },
           "The summary.json dict of the run so far.")
      .def_property_readonly("time_s", &Simulation::time, "Simulated time [s] (steps x physics step).")
      .def_property_readonly("steps", &Simulation::steps, "Physics steps taken.")
      .def_property_readonly("status", [](Simulation& s) { return std::string(sim::runStatusName(s.status())); },
                             "'running', or how the run ended: completed, goal_reached, stalled, timeout, estop,\n"
                             "diverged (the summary's statuses).")
      .def_property_readonly("physics_step_s", &Simulation::physicsStep, "The fixed physics step h [s].")
      .def_property_readonly("duration_s", &Simulation::duration, "When the run times out [s].")
      .def_property_readonly("scene", [](Simulation& s) { return s.scene().name; }, "The scene's name.")
      .def("set_operator", [](Simulation& s, const py::object& knob, const py::object& slider,
                              const py::object& direction, const py::object& quaternion, const py::object& bend,
                              const py::object& aim, const py::object& estop) {
            s.setOperator(operatorFromArgs(s.operatorControls().value_or(scenes::OperatorState{}), knob, slider,
                                           direction, quaternion, bend, aim, estop));
          }, py::kw_only(), py::arg("knob") = py::none(), py::arg("slider") = py::none(),
          py::arg("direction") = py::none(), py::arg("quaternion") = py::none(), py::arg("bend") = py::none(),
          py::arg("aim") = py::none(), py::arg("estop") = py::none(),
          "Drives the operator's controls from the next step on, instead of the teleop; they feed\n"
          "the controller through its ADC readings, as a teleop script does. Arguments left None keep\n"
          "the controls in force (at rest while the teleop drives: knob 0, slider 0, grow, joystick\n"
          "straight, e-stop off).\n"
          "knob, slider: fractions of travel [0, 1] (body pressure, motor speed); direction: 'grow'\n"
          "or 'retract'; the joystick as one of quaternion (w, x, y, z), bend (angle_rad in\n"
          "[0, pi], plane_rad; plane 0 bends toward the base's +y, pi/2 down) or aim {point_m:\n"
          "(x, y, z) [m], gain [rad/rad], max_bend_rad}; estop: bool.")
      .def_property_readonly("operator", [](Simulation& s) -> py::object {
            const auto controls = s.operatorControls();
            if (!controls) return py::none();
            return operatorAsDict(*controls);
          }, "The controls in force (a dict of set_operator's keywords), or None while the teleop drives.")
      .def("use_teleop", &Simulation::useTeleop, "Hands the operator back to the scene's teleop (from the next step).")
      .def("set_commands", [](Simulation& s, const py::object& p_body_pa, const py::object& p_act_pa,
                              const py::object& motor_v) {
            s.setCommands(commandsFromArgs(p_body_pa, p_act_pa, motor_v));
          }, py::kw_only(), py::arg("p_body_pa") = py::none(), py::arg("p_act_pa") = py::none(),
          py::arg("motor_v") = py::none(),
          "Bypasses the controller on the given channels from the next control period on: the\n"
          "body regulator's set-point p_body_pa [Pa gauge], the three actuators' p_act_pa (3 values\n"
          "[Pa], None for one the controller keeps), the motor voltage motor_v [V, + = retraction,\n"
          "within the supply]. Each call replaces the previous one; set_commands() hands every\n"
          "channel back. The e-stop still vents the volumes.")
      .def("commands", [](Simulation& s) { return commandDict(s.command(), s.commandOverride()); },
           "The commands the base station holds: p_body_pa, p_act_pa [Pa], motor_v [V], which\n"
           "channels are bypassed, and the controller's diagnostics (omega_d_radps,\n"
           "omega_est_radps, kappa_per_m, phi_rad, x_des_m, y_des_m, pi_integral_rad, flags).")
      .def("readings", [](Simulation& s) { return readingsDict(s.readings()); },
           "The controller's raw readings at the last step: r_p, r_m [ADC count], direction (-1 grow,\n"
           "+1 retract), quaternion (w, x, y, z), estop, encoder_count [count].")
      .def("link_positions", [](Simulation& s) {
            const auto pieces = s.pieces();
            py::array_t<double> a({static_cast<py::ssize_t>(pieces.size()), py::ssize_t{3}});
            auto r = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < pieces.size(); ++i) {
              for (std::size_t j = 0; j < 3; ++j) r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = pieces[i].position_m[j];
            }
            return a;
          }, "Centres of the body's pieces, world frame [m]: an (N, 3) array, the links from the base\n"
             "out, then the growing tip body (N = links + 1). A copy: it does not change as the run\n"
             "goes on.")
      .def("link_orientations", [](Simulation& s) {
            const auto pieces = s.pieces();
            py::array_t<double> a({static_cast<py::ssize_t>(pieces.size()), py::ssize_t{4}});
            auto r = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < pieces.size(); ++i) {
              const auto& q = pieces[i].orientation_xyzw;
              const auto row = static_cast<py::ssize_t>(i);
              r(row, 0) = q[3];
              r(row, 1) = q[0];
              r(row, 2) = q[1];
              r(row, 3) = q[2];
            }
            return a;
          }, "Orientations of the pieces as unit quaternions (w, x, y, z), piece frame -> world (the\n"
             "piece's local +x is the tube axis): an (N, 4) array in link_positions' order.")
      .def("tip", [](Simulation& s) { return vector3(s.tipPosition()); },
           "The tip (distal end of the body), world frame [m]: a (3,) array.")
      .def("tip_direction", [](Simulation& s) { return vector3(s.tipDirection()); },
           "The tip body's axis, a unit (3,) array, world frame.")
      .def("pressures", [](Simulation& s) {
            const sim::BaseStationState st = s.station();
            py::array_t<double> a(4);
            auto r = a.mutable_unchecked<1>();
            r(0) = st.p_body_pa;
            for (py::ssize_t i = 0; i < 3; ++i) r(i + 1) = st.p_act_pa[static_cast<std::size_t>(i)];
            return a;
          }, "Gauge pressures [Pa] of the body and the three pouch motors: a (4,) array.")
      .def_property_readonly("length_m", &Simulation::grownLength, "The body's everted (grown) length [m].")
      .def_property_readonly("tip_thrust_n", &Simulation::tipThrust,
                             "The growth motor's force on the tip at the last step [N] (trajectory.csv's\n"
                             "tip_thrust_n): what the tip pushes an obstacle with.")
      .def("base_station", [](Simulation& s) { return stationDict(s.station(), s.encoderCount()); },
           "The base station's state (sim/base_station/base_station.h) as a dict, SI, pressures gauge\n"
           "[Pa]: pressures, regulator set-points, tank, length, growth speed, slack, tail tension,\n"
           "spool speed and angle, modes, air flows and masses, encoder_count.")
      .def("contacts", [](Simulation& s) { return contactsDict(s.contacts()); },
           "The body's contact points after the last step, one row each, as a dict of arrays: piece\n"
           "(index in link_positions), other_piece (-1: not the body), other_dynamic (the dynamic\n"
           "obstacle part in scene order, -1: none; both -1: static geometry), point_m (K, 3) [m],\n"
           "normal (K, 3) unit from the other body into the piece, normal_force_n (K,) [N],\n"
           "force_n (K, 3) normal + friction force on the piece [N], depth_m (K,) [m].")
      .def("state_hash", [](Simulation& s) { return hex(s.stateHash()); },
           "FNV-1a digest of the body's and the base station's state: summary.json's state_hash.")
      .def("capture", &Simulation::capture,
           "The run's whole state (vinesim.State). The live run goes on as a run restored from it\n"
           "would, bit for bit.")
      .def("restore", &Simulation::restore, py::arg("state"),
           "Continues from a captured state of the same scene (ValueError for another).")
      .def("render", [](Simulation& s, const std::string& camera, const std::pair<int, int>& size, bool overlay,
                        const std::string& backend) {
            const render::Backend b = render::parseBackend(backend);
            render::Image image;
            {
              py::gil_scoped_release release;
              image = s.render(camera, size.first, size.second, overlay, b);
            }
            py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(image.height_px),
                                         static_cast<py::ssize_t>(image.width_px), py::ssize_t{3}});
            std::copy(image.rgb.begin(), image.rgb.end(), a.mutable_data());
            return a;
          }, py::arg("camera") = "overview", py::arg("size") = std::make_pair(640, 480), py::arg("overlay") = false,
          py::arg("backend") = "osmesa",
          "The frame now, off-screen, through the CLI's renderer: an (H, W, 3) uint8 RGB array, top\n"
          "row first. camera: a scene camera, 'auto', 'overview' or 'tip'; size (W, H) [px];\n"
          "overlay: the CLI's --overlay text; backend: 'osmesa' or 'egl'. Releases the GIL.");
}

}  // namespace vine::python
