#include "verify/mujoco_model.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace etalon {

namespace {

constexpr const char* kFileName = "etalon_body.xml";

std::string g17(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// MuJoCo's XML parser and compiler are not documented as reentrant; one compilation at a time.
std::mutex& compile_mutex() {
  static std::mutex m;
  return m;
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const noexcept {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

}  // namespace

std::string mujoco_body_mjcf(const Eigen::Matrix3d& J, double mass, double timestep) {
  require_positive(mass, "MuJoCo body mass");
  require_positive(timestep, "MuJoCo timestep");
  require_finite(Eigen::Vector3d(J.diagonal()), "MuJoCo body inertia diagonal");
  require_finite(Eigen::Vector3d(J(0, 1), J(0, 2), J(1, 2)), "MuJoCo body inertia products");
  // fullinertia = "Ixx Iyy Izz Ixy Ixz Iyz", the matrix entries themselves.
  const std::string inertia = g17(J(0, 0)) + " " + g17(J(1, 1)) + " " + g17(J(2, 2)) + " " + g17(J(0, 1)) + " " +
                              g17(J(0, 2)) + " " + g17(J(1, 2));
  // The two actuators act on nothing (gear 0, gain 0): they exist for their activations, whose
  // rates the control callback supplies (dyntype "user").
  return "<mujoco model=\"etalon_body\">\n"
         "  <option timestep=\"" + g17(timestep) + "\" integrator=\"RK4\" gravity=\"0 0 0\"/>\n"
         "  <worldbody>\n"
         "    <body name=\"body\">\n"
         "      <freejoint name=\"free\"/>\n"
         "      <inertial pos=\"0 0 0\" mass=\"" + g17(mass) + "\" fullinertia=\"" + inertia + "\"/>\n"
         "    </body>\n"
         "  </worldbody>\n"
         "  <actuator>\n"
         "    <general name=\"s\" joint=\"free\" dyntype=\"user\" gaintype=\"fixed\" gainprm=\"0\" biastype=\"none\" "
         "gear=\"0 0 0 0 0 0\"/>\n"
         "    <general name=\"omega0\" joint=\"free\" dyntype=\"user\" gaintype=\"fixed\" gainprm=\"0\" "
         "biastype=\"none\" gear=\"0 0 0 0 0 0\"/>\n"
         "  </actuator>\n"
         "</mujoco>\n";
}

void MujocoModelDeleter::operator()(mjModel_* model) const noexcept { mj_deleteModel(model); }

MujocoModel compile_mujoco_body(const Eigen::Matrix3d& inertia, double mass, double timestep) {
  const std::string xml = mujoco_body_mjcf(inertia, mass, timestep);
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // ~2 MB of file-name table: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kFileName, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the model's in-memory file");
  const int file = mj_findFileVFS(vfs.get(), kFileName);
  if (file < 0) throw std::runtime_error("MuJoCo: the model's in-memory file is missing");
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  std::array<char, 1024> error{};
  mjModel* model = nullptr;
  {
    const std::lock_guard<std::mutex> lock(compile_mutex());
    model = mj_loadXML(kFileName, vfs.get(), error.data(), static_cast<int>(error.size()));
  }
  if (!model) {
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> entries(inertia.data());
    std::string values;
    for (int i = 0; i < 9; ++i) values += (i ? ", " : "") + format_number(entries[i]);
    throw std::invalid_argument("MuJoCo refuses the body with inertia [" + values + "]: " + error.data());
  }
  return MujocoModel(model);
}

Eigen::Matrix3d compiled_inertia(const mjModel_& m) {
  // Body 1 (body 0 is the world).
  const Eigen::Quaterniond iquat(m.body_iquat[4], m.body_iquat[5], m.body_iquat[6], m.body_iquat[7]);
  const Eigen::Matrix3d R = iquat.normalized().toRotationMatrix();
  const Eigen::Vector3d principal(m.body_inertia[3], m.body_inertia[4], m.body_inertia[5]);
  return R * principal.asDiagonal() * R.transpose();
}

std::string mujoco_version() { return std::string("MuJoCo ") + mj_versionString(); }

}  // namespace etalon
