// VampCollisionChecker in a bench_mpi built without VAMP: a job that asks for it is an error
// that says how to get it.

#include "bench_mpi/robot.hpp"

namespace bench_mpi {

struct VampCollisionChecker::Checks {};

bool VampCollisionChecker::available() { return false; }

VampCollisionChecker::VampCollisionChecker(const RobotProblem&, const SourceLocation& where) {
    throw JobError(where,
                   "collision_checker = vamp: this bench_mpi was built without VAMP; build OMPL "
                   "2.x with it (cluster/build-ompl.sh SRC PREFIX --with-vamp), then bench_mpi "
                   "against that OMPL (cmake -DCMAKE_PREFIX_PATH=PREFIX), as docs/install.md says");
}

VampCollisionChecker::~VampCollisionChecker() = default;

bool VampCollisionChecker::isValid(const double*) const { return false; }
bool VampCollisionChecker::motionValid(const double*, const double*) const { return false; }
std::string VampCollisionChecker::description() const { return {}; }

}  // namespace bench_mpi
