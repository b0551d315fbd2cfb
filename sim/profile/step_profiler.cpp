#include "sim/profile/step_profiler.h"

namespace vine::sim {
namespace {

struct PhaseInfo {
  const char* key;
  const char* label;
  std::size_t parent;
};

// In enum order.
constexpr std::array<PhaseInfo, kPhaseCount> kPhases{{
    {"teleop", "operator input", kPhaseCount},
    {"controller", "controller", kPhaseCount},
    {"base_station", "base station (CVODE)", kPhaseCount},
    {"body_prepare", "body preparation", kPhaseCount},
    {"bullet", "Bullet step", kPhaseCount},
    {"broad_phase", "broad phase", index(Phase::kBullet)},
    {"narrow_phase", "narrow phase", index(Phase::kBullet)},
    {"solver", "solver", index(Phase::kBullet)},
    {"chain_solve", "chain solve", index(Phase::kSolver)},
    {"pgs_iterations", "PGS iterations", index(Phase::kSolver)},
    {"integration", "integration", index(Phase::kBullet)},
    {"growth_freezing", "growth and freezing", kPhaseCount},
    {"feedback", "body feedback", kPhaseCount},
    {"scene_checks", "scene checks", kPhaseCount},
    {"logging", "logging", kPhaseCount},
}};
static_assert(index(Phase::kLogging) + 1 == kPhaseCount, "kPhases lists every phase");

}  // namespace

const char* phaseKey(Phase p) { return kPhases[index(p)].key; }
const char* phaseLabel(Phase p) { return kPhases[index(p)].label; }
std::size_t phaseParent(Phase p) { return kPhases[index(p)].parent; }

}  // namespace vine::sim
