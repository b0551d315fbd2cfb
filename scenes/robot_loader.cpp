#include "scenes/robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/schema.h"
#include "scenes/yaml_document.h"

namespace vine::scenes {

namespace {

// The most links a body may be cut into. The presets have 300 (archaeology,
// 7.5 m at 2.5 cm) and 400 (competition, 10 m); each link is a Bullet body
// with a joint, and the step time grows with their number, so a typo in
// link_length (0.001 mm) would otherwise start a run that never ends.
// 5x the presets' count leaves room for finer discretisation studies.
constexpr double kMaxLinks = 2000.0;

void readIf(std::optional<double> v, double& field) {
  if (v) field = *v;
}

// base_station: the plant constants a user is likely to vary (scenes-notes
// and physics-notes give most as estimates); the rest stay at the preset.
void readStation(const Node& n, RobotConfig& rc, Diagnostics& diags) {
  namespace bs = model::base_station;
  MapReader m(n, diags, "robot base_station");
  if (!m.valid()) return;
  bs::BaseStationParams& st = rc.station;
  if (const auto variant = m.choice<int>("variant", {{"standard", 0}, {"narrow_tubing", 1}}); variant == 1) {
    if (rc.preset == "archaeology") {
      st = bs::archaeologyNarrowTubingStation();
    } else {
      m.error("variant", "robot base_station: variant narrow_tubing exists for the archaeology preset only");
    }
  }
  readIf(m.number("base_volume_m3", Need::Optional, Range::positive()), st.base_volume_m3);
  if (const Node* c = m.node("compressor")) {
    MapReader r(*c, diags, "robot base_station compressor");
    readIf(r.number("free_air_flow_m3ps", Need::Optional, Range::positive()), st.compressor.free_air_flow_m3ps);
    readIf(r.number("flow_drop_at_cutout", Need::Optional, Range::fraction()), st.compressor.flow_drop_at_cutout);
    readIf(r.number("tank_volume_m3", Need::Optional, Range::positive()), st.compressor.tank_volume_m3);
    readIf(r.quantity("cut_in", dim::pressure(), Need::Optional, Range::positive()), st.compressor.cut_in_pa);
    readIf(r.quantity("cut_out", dim::pressure(), Need::Optional, Range::positive()), st.compressor.cut_out_pa);
    r.finish();
  }
  if (const Node* g = m.node("regulator")) {
    MapReader r(*g, diags, "robot base_station regulator");
    readIf(r.quantity("time_constant", dim::time(), Need::Optional, Range::positive()), st.regulator.time_constant_s);
    readIf(r.quantity("proportional_band", dim::pressure(), Need::Optional, Range::positive()),
           st.regulator.proportional_band_pa);
    r.finish();
  }
  for (const char* which : {"body_tube", "actuator_tube"}) {
    if (const Node* t = m.node(which)) {
      bs::TubeParams& tube = std::string(which) == "body_tube" ? st.body_tube : st.actuator_tube;
      MapReader r(*t, diags, std::string("robot base_station ") + which);
      readIf(r.quantity("length", dim::length(), Need::Optional, Range::positive()), tube.length_m);
      readIf(r.quantity("diameter", dim::length(), Need::Optional, Range::positive()), tube.diameter_m);
      readIf(r.number("dead_volume_m3", Need::Optional, Range::nonNegative()), tube.dead_volume_m3);
      r.finish();
    }
  }
  if (const Node* l = m.node("leak")) {
    MapReader r(*l, diags, "robot base_station leak");
    const auto d = r.quantity("diameter", dim::length(), Need::Required, Range::nonNegative());
    const double cd = r.number("discharge_coefficient", Need::Optional, Range{0.0, 1.0, true, false}).value_or(0.6);
    r.finish();
    if (d) st.leak = *d > 0.0 ? bs::orificeOfDiameter(*d, cd, st.gas) : bs::OrificeParams{0.0, st.leak.critical_ratio};
  }
  if (const Node* mo = m.node("motor")) {
    MapReader r(*mo, diags, "robot base_station motor");
    readIf(r.number("resistance_ohm", Need::Optional, Range::positive()), st.motor.resistance_ohm);
    readIf(r.number("torque_constant_nmpa", Need::Optional, Range::positive()), st.motor.torque_constant_nmpa);
    readIf(r.number("gear_ratio", Need::Optional, Range::positive()), st.motor.gear_ratio);
    readIf(r.number("coulomb_nm", Need::Optional, Range::nonNegative()), st.motor.coulomb_nm);
    readIf(r.number("viscous_nmspr", Need::Optional, Range::nonNegative()), st.motor.viscous_nmspr);
    readIf(r.number("inertia_kgm2", Need::Optional, Range::positive()), st.motor.inertia_kgm2);
    if (auto v = r.integer("encoder_counts_per_motor_rev", Need::Optional, 1, 1L << 20)) {
      st.motor.encoder_counts_per_motor_rev = static_cast<int>(*v);
    }
    r.finish();
  }
  // A passive reel instead of the motor-driven spool: no drive, its own inertia and friction.
  if (const Node* re = m.node("reel")) {
    if (m.has("motor")) {
      m.error("reel", "robot base_station: give a 'motor' (a motor-driven spool) or a 'reel' (a passive one), not both");
    }
    MapReader r(*re, diags, "robot base_station reel");
    st.motor.present = false;
    readIf(r.number("inertia_kgm2", Need::Required, Range::positive()), st.motor.inertia_kgm2);
    readIf(r.number("coulomb_nm", Need::Required, Range::nonNegative()), st.motor.coulomb_nm);
    readIf(r.number("viscous_nmspr", Need::Required, Range::nonNegative()), st.motor.viscous_nmspr);
    r.finish();
  }
  if (const Node* sp = m.node("spool")) {
    MapReader r(*sp, diags, "robot base_station spool");
    readIf(r.quantity("hub_radius", dim::length(), Need::Optional, Range::positive()), st.spool.hub_radius_m);
    readIf(r.quantity("tube_thickness", dim::length(), Need::Optional, Range::positive()), st.spool.tube_thickness_m);
    readIf(r.quantity("string_thickness", dim::length(), Need::Optional, Range::positive()),
           st.spool.string_thickness_m);
    r.finish();
  }
  if (const Node* gr = m.node("growth")) {
    MapReader r(*gr, diags, "robot base_station growth");
    readIf(r.quantity("yield", dim::pressure(), Need::Optional, Range::positive()), st.growth.yield_pa);
    readIf(r.number("fluidity_mpspa", Need::Optional, Range::positive()), st.growth.fluidity_mpspa);
    readIf(r.number("capstan_mu", Need::Optional, Range::nonNegative()), st.growth.capstan_mu);
    readIf(r.number("tail_drag_npm", Need::Optional, Range::nonNegative()), st.growth.tail_drag_npm);
    readIf(r.number("inversion_loss_n", Need::Optional, Range::nonNegative()), st.growth.inversion_loss_n);
    r.finish();
  }
  m.finish();
}

}  // namespace

double initialLength(const RobotConfig& robot) { return std::max(0.1, 2.0 * robot.body.link_length_m); }

const std::vector<std::string>& robotPresetNames() {
  static const std::vector<std::string> names{"competition", "archaeology"};
  return names;
}

std::optional<RobotConfig> compileRobot(const Node& root, const std::string& source, Diagnostics& diags) {
  MapReader r(root, diags, "robot");
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  RobotConfig rc;
  rc.source = source;
  r.string("kind");  // checked by the caller
  const std::optional<std::string> preset = r.string("preset", Need::Required);
  if (preset == "competition") {
    rc.body = model::competitionRobot();
    rc.controller = controller::competitionConfig();
    rc.station = model::base_station::competitionStation();
  } else if (preset == "archaeology") {
    rc.body = model::archaeologyRobot();
    rc.controller = controller::archaeologyConfig();
    rc.station = model::base_station::archaeologyStation();
  } else if (preset) {
    r.error("preset", "robot: 'preset' must be competition or archaeology, got '" + *preset + "'");
  }
  rc.preset = preset.value_or("");
  rc.name = r.string("name").value_or(rc.preset);
  const controller::ControllerConfig preset_ctrl = rc.controller;
  model::RobotDescription& b = rc.body;
  controller::ControllerConfig& c = rc.controller;

  // Where a link count over the limit is reported: the link length if the
  // file gives one, else the body length, else the robot as a whole.
  SourceMark discretisation_mark = r.mark();
  bool explicit_wall_areal = false;
  bool explicit_act_areal = false;
  bool explicit_act_film_t = false;
  bool explicit_act_film_e = false;
  bool explicit_torsion = false;
  if (const Node* n = r.node("body")) {
    MapReader m(*n, diags, "robot body");
    readIf(m.quantity("radius", dim::length(), Need::Optional, Range::positive()), b.body_radius_m);
    readIf(m.quantity("wall_thickness", dim::length(), Need::Optional, Range::positive()), b.wall_thickness_m);
    readIf(m.quantity("length_max", dim::length(), Need::Optional, Range::positive()), b.body_length_max_m);
    if (m.hasQuantity("length_max", dim::length())) discretisation_mark = m.markOf(m.keyOf("length_max", dim::length()));
    readIf(m.quantity("pressure_max", dim::pressure(), Need::Optional, Range::positive()), b.pressure_max_pa);
    readIf(m.quantity("steering_pressure_max", dim::pressure(), Need::Optional, Range::positive()),
           b.steering_pressure_max_pa);
    const std::optional<double> areal = m.number("wall_areal_density_kgpm2", Need::Optional, Range::positive());
    explicit_wall_areal = areal.has_value();
    readIf(areal, b.wall_areal_density_kgpm2);
    readIf(m.number("tape_mass_per_length_kgpm", Need::Optional, Range::nonNegative()), b.tape_mass_per_length_kgpm);
    readIf(m.number("accessory_mass_per_length_kgpm", Need::Optional, Range::nonNegative()),
           b.accessory_mass_per_length_kgpm);
    if (const Node* mat = m.node("material")) {
      MapReader mm(*mat, diags, "robot body material");
      if (auto name = mm.string("name")) b.wall_material.name = *name;
      readIf(mm.number("density_kgpm3", Need::Optional, Range::positive()), b.wall_material.density_kgpm3);
      readIf(mm.quantity("youngs_modulus", dim::pressure(), Need::Optional, Range::positive()),
             b.wall_material.youngs_modulus_pa);
      mm.finish();
    }
    m.finish();
  }
  if (const Node* n = r.node("actuators")) {
    MapReader m(*n, diags, "robot actuators");
    if (const auto count = m.integer("count", Need::Optional, 0, 3)) b.actuator_count = static_cast<int>(*count);
    readIf(m.quantity("radius", dim::length(), Need::Optional, Range::positive()), b.actuator_radius_m);
    const std::optional<double> areal = m.number("wall_areal_density_kgpm2", Need::Optional, Range::nonNegative());
    explicit_act_areal = areal.has_value();
    readIf(areal, b.actuator_wall_areal_density_kgpm2);
    if (const auto angles = m.vector3("angles", &dim::angle())) {
      b.actuator_angles_rad = {(*angles)[0], (*angles)[1], (*angles)[2]};
    }
    readIf(m.quantity("pouch_length", dim::length(), Need::Optional, Range::positive()), b.pouch_length_m);
    const std::optional<double> film_t = m.quantity("wall_thickness", dim::length(), Need::Optional, Range::positive());
    explicit_act_film_t = film_t.has_value();
    readIf(film_t, b.actuator_wall_thickness_m);
    const std::optional<double> film_e = m.quantity("youngs_modulus", dim::pressure(), Need::Optional, Range::positive());
    explicit_act_film_e = film_e.has_value();
    readIf(film_e, b.actuator_film_modulus_pa);
    m.finish();
  }
  if (const Node* n = r.node("tip_cap")) {
    MapReader m(*n, diags, "robot tip_cap");
    if (auto present = m.boolean("present")) b.tip_cap.present = *present;
    readIf(m.quantity("inner_diameter", dim::length(), Need::Optional, Range::positive()), b.tip_cap.inner_diameter_m);
    readIf(m.quantity("length", dim::length(), Need::Optional, Range::positive()), b.tip_cap.length_m);
    readIf(m.quantity("mass", dim::mass(), Need::Optional, Range::positive()), b.tip_cap.mass_kg);
    readIf(m.quantity("wall_thickness", dim::length(), Need::Optional, Range::positive()),
           b.tip_cap.wall_thickness_m);
    readIf(m.quantity("nose_length", dim::length(), Need::Optional, Range::positive()), b.tip_cap.nose_length_m);
    m.finish();
  }
  if (const Node* n = r.node("discretisation")) {
    MapReader m(*n, diags, "robot discretisation");
    readIf(m.quantity("link_length", dim::length(), Need::Optional, Range::positive()), b.link_length_m);
    if (m.hasQuantity("link_length", dim::length())) discretisation_mark = m.markOf(m.keyOf("link_length", dim::length()));
    // The file gives the two constants per joint, at its link length; the description keeps them per body length
    // (a joint spans l), so a link length given alone keeps the preset's damping and twist per body length.
    if (const auto c_joint = m.number("joint_damping_nms_per_rad", Need::Optional, Range::nonNegative())) {
      b.bending_damping_nm2s_per_rad = *c_joint * b.link_length_m;
    }
    const std::optional<double> k = m.number("torsion_stiffness_nm_per_rad", Need::Optional, Range::nonNegative());
    explicit_torsion = k.has_value();
    if (k) b.torsional_rigidity_nm2_per_rad = *k * b.link_length_m;
    m.finish();
  }
  if (const double links = b.link_length_m > 0.0 ? std::ceil(b.body_length_max_m / b.link_length_m) : 0.0;
      links > kMaxLinks) {
    diags.error(discretisation_mark, "robot discretisation: link_length " + num(b.link_length_m) + " m over length_max " +
                                         num(b.body_length_max_m) + " m gives " + num(links) +
                                         " links, more than the limit of " + num(kMaxLinks) + " (link_length >= " +
                                         num(b.body_length_max_m / kMaxLinks) + " m for this body)");
  }

  // Values the presets derive from others follow those others unless given:
  // areal densities (material x thickness; actuators of the body sheet) and
  // the torsion spring GJ / l of the wall (model/robot_description.cpp).
  if (!explicit_wall_areal) b.wall_areal_density_kgpm2 = b.wall_material.density_kgpm3 * b.wall_thickness_m;
  if (!explicit_act_areal) b.actuator_wall_areal_density_kgpm2 = b.wall_areal_density_kgpm2;
  if (!explicit_act_film_t) b.actuator_wall_thickness_m = b.wall_thickness_m;
  if (!explicit_act_film_e) b.actuator_film_modulus_pa = b.wall_material.youngs_modulus_pa;
  if (!explicit_torsion) b.torsional_rigidity_nm2_per_rad = model::wallTorsionalRigidity(b);

  // Controller: the knob, slider and joystick scales of the presets are tied
  // to the body's pressure limits; they follow them unless set explicitly.
  c.p_max_body_pa = b.pressure_max_pa;
  c.p_max_steer_pa = b.steering_pressure_max_pa;
  c.psi_rad = b.actuator_angles_rad;
  bool explicit_cp = false;
  bool explicit_c = false;
  bool explicit_encoder = false;
  SourceMark ctrl_mark = r.mark();
  if (const Node* n = r.node("controller")) {
    ctrl_mark = n->mark;
    MapReader m(*n, diags, "robot controller");
    readIf(m.quantity("dt", dim::time(), Need::Optional, Range::positive()), c.dt_s);
    if (auto v = m.integer("adc_max_count", Need::Optional, 1, 65535)) c.adc_max_count = static_cast<int>(*v);
    const std::optional<double> cp = m.number("c_p_pa_per_count", Need::Optional, Range::positive());
    explicit_cp = cp.has_value();
    readIf(cp, c.c_p_pa_per_count);
    readIf(m.number("r_p0_count", Need::Optional, Range::nonNegative()), c.r_p0_count);
    readIf(m.quantity("p_max_body", dim::pressure(), Need::Optional, Range::positive()), c.p_max_body_pa);
    readIf(m.number("c_m_radps_per_count", Need::Optional, Range::positive()), c.c_m_radps_per_count);
    readIf(m.number("r_m0_count", Need::Optional, Range::nonNegative()), c.r_m0_count);
    readIf(m.number("k_p_v_per_radps", Need::Optional, Range::nonNegative()), c.k_p_v_per_radps);
    readIf(m.number("k_i_v_per_rad", Need::Optional, Range::nonNegative()), c.k_i_v_per_rad);
    readIf(m.number("friction_cancel_v", Need::Optional, Range::nonNegative()), c.friction_cancel_v);
    if (auto v = m.boolean("backdrive_rule_enabled")) c.backdrive_rule_enabled = *v;
    readIf(m.number("supply_v", Need::Optional, Range::positive()), c.supply_v);
    if (auto v = m.boolean("pwm_quantize")) c.pwm_quantize = *v;
    if (auto v = m.integer("pwm_bits", Need::Optional, 1, 30)) c.pwm_bits = static_cast<int>(*v);
    if (auto v = m.integer("encoder_counts_per_rev", Need::Optional, 1, 1L << 30)) {
      c.encoder_counts_per_rev = static_cast<int>(*v);
      explicit_encoder = true;
    }
    readIf(m.quantity("joystick_length", dim::length(), Need::Optional, Range::positive()), c.joystick_length_m);
    readIf(m.number("tip_gain"), c.tip_gain);
    const std::optional<double> cm = m.number("c_m_per_pa", Need::Optional, Range::positive());
    explicit_c = cm.has_value();
    readIf(cm, c.c_m_per_pa);
    readIf(m.quantity("p_max_steer", dim::pressure(), Need::Optional, Range::positive()), c.p_max_steer_pa);
    if (auto v = m.choice<controller::RedundancyMethod>(
            "redundancy_method", {{"iterative", controller::RedundancyMethod::kIterative},
                                  {"closed_form", controller::RedundancyMethod::kClosedForm}})) {
      c.redundancy_method = *v;
    }
    readIf(m.quantity("redundancy_tol", dim::pressure(), Need::Optional, Range::positive()), c.redundancy_tol_pa);
    if (auto v = m.integer("redundancy_max_iter", Need::Optional, 1, 1000)) c.redundancy_max_iter = static_cast<int>(*v);
    m.finish();
  }
  SourceMark station_mark = r.mark();
  if (const Node* n = r.node("base_station")) {
    station_mark = n->mark;
    readStation(*n, rc, diags);
  }
  r.finish();
  if (!explicit_cp) c.c_p_pa_per_count = c.p_max_body_pa / static_cast<double>(c.adc_max_count);
  // Keep the preset's joystick-to-tip scale at full bend: c * p_max_steer.
  if (!explicit_c && preset_ctrl.p_max_steer_pa > 0.0) {
    c.c_m_per_pa = preset_ctrl.c_m_per_pa * preset_ctrl.p_max_steer_pa / c.p_max_steer_pa;
  }
  // The station plant models the same robot, motor supply and encoder.
  model::base_station::BaseStationParams& st = rc.station;
  st.robot = b;
  st.spool.string_length_m = b.body_length_max_m;  // "a string the length of the robot body" (paper)
  st.spool.tube_length_m = b.body_length_max_m;
  st.motor.supply_v = c.supply_v;
  const long station_counts = std::lround(st.motor.encoder_counts_per_motor_rev * st.motor.gear_ratio);
  if (!explicit_encoder) c.encoder_counts_per_rev = static_cast<int>(station_counts);
  if (diags.size() != before) return std::nullopt;

  if (c.encoder_counts_per_rev != station_counts) {
    diags.error(ctrl_mark, "robot controller: encoder_counts_per_rev (" + std::to_string(c.encoder_counts_per_rev) +
                               ") differs from the base station's motor counts x gear ratio (" +
                               std::to_string(station_counts) + ")");
  }
  if (const std::string problem = model::base_station::validate(st); !problem.empty()) {
    diags.error(station_mark, "robot base_station: " + problem);
  }
  // A command above the body's limit is a pressure above its max.
  if (c.p_max_body_pa > b.pressure_max_pa) {
    diags.error(ctrl_mark, "robot controller: p_max_body (" + num(c.p_max_body_pa / 1000.0) +
                               " kPa) is above the body's pressure_max (" + num(b.pressure_max_pa / 1000.0) + " kPa)");
  }
  if (c.p_max_steer_pa > b.steering_pressure_max_pa) {
    diags.error(ctrl_mark, "robot controller: p_max_steer (" + num(c.p_max_steer_pa / 1000.0) +
                               " kPa) is above the body's steering_pressure_max (" +
                               num(b.steering_pressure_max_pa / 1000.0) + " kPa)");
  }
  if (const std::string problem = model::validate(b); !problem.empty()) {
    diags.error(r.mark(), "robot body: " + problem);
  }
  for (const std::string& problem : controller::validate(c)) {
    diags.error(ctrl_mark, "robot controller: " + problem);
  }
  if (diags.size() != before) return std::nullopt;
  return rc;
}

LoadResult<RobotConfig> loadRobot(const std::string& file_or_preset, const std::vector<Override>& overrides) {
  Node root;
  std::string source = file_or_preset;
  const auto& presets = robotPresetNames();
  if (std::find(presets.begin(), presets.end(), file_or_preset) != presets.end()) {
    root.kind = Node::Kind::Map;
    root.mark = SourceMark{"preset:" + file_or_preset, 0, 0};
    Node value;
    value.kind = Node::Kind::Scalar;
    value.text = file_or_preset;
    value.mark = root.mark;
    root.entries.push_back(MapEntry{"preset", root.mark, value});
    source = "preset:" + file_or_preset;
  } else {
    LoadResult<Node> doc = parseYamlFile(file_or_preset);
    if (!doc.ok()) return LoadResult<RobotConfig>::failure(std::move(doc.diagnostics));
    root = std::move(*doc.value);
    const Node* kind = root.find("kind");
    if (kind != nullptr && !(kind->isScalar() && kind->text == "robot")) {
      return LoadResult<RobotConfig>::failure(
          {Diagnostic{kind->mark.file, kind->mark.line, kind->mark.col,
                      "expected a robot file (kind: robot), got kind '" + kind->text + "'"}});
    }
  }
  Diagnostics diags;
  for (const Override& o : overrides) applyOverride(root, o, diags);
  std::optional<RobotConfig> rc = diags.empty() ? compileRobot(root, source, diags) : std::nullopt;
  if (!diags.empty() || !rc) return LoadResult<RobotConfig>::failure(diags.take());
  return LoadResult<RobotConfig>::success(std::move(*rc));
}

}  // namespace vine::scenes
