#include "sim/body/body_state.h"

#include <cstring>

namespace vine::sim {

namespace {

class Fnv1a {
 public:
  template <typename T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) {
      hash_ ^= b;
      hash_ *= 1099511628211ULL;
    }
  }
  template <typename T, std::size_t N>
  void add(const std::array<T, N>& values) {
    for (const T& v : values) add(v);
  }
  void add(const BodyKinematics& k) {
    add(k.position_m);
    add(k.orientation_xyzw);
    add(k.linear_velocity_mps);
    add(k.angular_velocity_radps);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

}  // namespace

std::uint64_t stateHash(const BodyState& state) {
  Fnv1a h;
  h.add(state.steps);
  h.add(state.links);
  for (const PieceState& p : state.pieces) {
    h.add(p.kinematics);
    h.add(static_cast<unsigned char>(p.frozen ? 1 : 0));
    h.add(p.rest_time_s);
    h.add(p.rest_anchor.position_m);
    h.add(p.rest_anchor.orientation_xyzw);
    h.add(p.joint_force_n);
    h.add(p.joint_torque_nm);
    h.add(p.hold_force_n);
    h.add(p.hold_normal);
  }
  for (const BodyKinematics& k : state.environment) h.add(k);
  return h.value();
}

}  // namespace vine::sim
