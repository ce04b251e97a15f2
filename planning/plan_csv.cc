#include "planning/plan_csv.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "core/util/file_io.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

// Writes one CSV: header, then one row per knot produced by `row` (values after t).
std::string WriteCsv(const fs::path& path, const std::vector<std::string>& columns,
                     const Plan& plan, const std::function<void(int, std::ostream&)>& row) {
  std::ostringstream file;
  file.precision(17);
  file << "t";
  for (const std::string& c : columns) file << "," << c;
  file << "\n";
  for (int k = 0; k < plan.num_knots(); ++k) {
    file << plan.knots[k].t;
    row(k, file);
    file << "\n";
  }
  WriteFileAtomically(path.string(), file.str(), "CSV file");
  return path.string();
}

void Put(std::ostream& out, const Eigen::Ref<const Eigen::VectorXd>& x) {
  for (int i = 0; i < x.size(); ++i) out << "," << x[i];
}

std::vector<std::string> Xyz(const std::string& prefix) {
  return {prefix + "_x", prefix + "_y", prefix + "_z"};
}

std::vector<std::string> Concat(std::vector<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

}  // namespace

std::vector<std::string> ExportPlanCsv(const Plan& plan, const std::string& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw std::runtime_error(directory + ": cannot create the CSV folder");
  }
  const fs::path dir(directory);
  std::vector<std::string> written;
  written.push_back(WriteCsv(dir / "q.csv", plan.q_names, plan,
                             [&](int k, std::ostream& o) { Put(o, plan.knots[k].q); }));
  written.push_back(WriteCsv(dir / "v.csv", plan.v_names, plan,
                             [&](int k, std::ostream& o) { Put(o, plan.knots[k].v); }));
  written.push_back(WriteCsv(dir / "time.csv", {"h"}, plan,
                             [&](int k, std::ostream& o) { o << "," << plan.knots[k].h; }));
  written.push_back(WriteCsv(dir / "com.csv",
                             Concat({Xyz("com"), Xyz("com_velocity"), Xyz("com_acceleration")}),
                             plan, [&](int k, std::ostream& o) {
                               Put(o, plan.knots[k].com);
                               Put(o, plan.knots[k].com_velocity);
                               Put(o, plan.knots[k].com_acceleration);
                             }));
  written.push_back(WriteCsv(dir / "momentum.csv",
                             Concat({Xyz("angular_momentum"), Xyz("angular_momentum_rate")}), plan,
                             [&](int k, std::ostream& o) {
                               Put(o, plan.knots[k].angular_momentum);
                               Put(o, plan.knots[k].angular_momentum_rate);
                             }));
  for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
    const ContactModel& c = plan.contacts[j];
    std::vector<std::vector<std::string>> parts = {{"active"}, Xyz("force"), Xyz("torque")};
    for (std::size_t i = 0; i < c.points_on_frame.size(); ++i) {
      parts.push_back(Xyz("point" + std::to_string(i)));
    }
    written.push_back(WriteCsv(dir / ("contact_" + c.name + ".csv"), Concat(parts), plan,
                               [&](int k, std::ostream& o) {
                                 const PlanContactState& s = plan.knots[k].contacts[j];
                                 o << "," << (s.active ? 1 : 0);
                                 Put(o, s.force_W);
                                 Put(o, s.torque_W);
                                 for (const Eigen::Vector3d& p : s.points_W) Put(o, p);
                               }));
  }
  return written;
}

}  // namespace wbp
