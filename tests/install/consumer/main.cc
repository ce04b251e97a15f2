// Loads a robot model with an installed wbp and prints its sizes: the smallest real use of
// find_package(wbp). Usage: wbp_consumer <model.urdf>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/model/urdf_loader.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: wbp_consumer <model.urdf>\n";
    return 2;
  }
  try {
    std::vector<std::string> warnings;
    const wbp::Model model = wbp::LoadUrdfModel(argv[1], wbp::UrdfLoadOptions{}, &warnings);
    std::cout << "model " << model.name << " nq " << model.nq << " nv " << model.nv << " frames "
              << model.num_frames() << " warnings " << warnings.size() << "\n";
    for (const std::string& warning : warnings) std::cout << "warning: " << warning << "\n";
  } catch (const std::exception& e) {
    std::cerr << "wbp_consumer: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
