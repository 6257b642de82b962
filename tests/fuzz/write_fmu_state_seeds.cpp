// Writes the seed corpus of the fmu_state fuzz target into the folder given as the argument: for
// every project FMU and every preparation of the target, the payload of the state the FMU saves
// there (which the target frames itself), and once per FMU the whole serialized state as raw bytes.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fmu/state_archive.hpp"
#include "fmu_state_support.hpp"

int main(int argc, char** argv) {
  using namespace flexarm::fuzz::state;
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_fmu_state_seeds FOLDER\n");
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  std::filesystem::create_directories(folder);
  auto write = [&](const std::string& name, std::uint8_t selector, int preparation, const std::vector<std::uint8_t>& body) {
    std::ofstream out(folder / name, std::ios::binary);
    const char header[2] = {static_cast<char>(selector), static_cast<char>(preparation)};
    out.write(header, 2);
    out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  };
  for (int fmu = 0; fmu < kFmus; ++fmu) {
    const FmuDefinition& d = definition(fmu);
    for (int p = 0; p < kPreparations; ++p) {
      InstancePtr instance = instantiate(d);
      prepare(*instance, p);
      fmi2FMUstate state = nullptr;
      flexarm::fuzz::require(instance->getFmuState(&state) == fmi2OK, "save a state");
      const std::vector<std::uint8_t> bytes = serialized(*instance, state);
      const std::string stem = d.modelIdentifier() + "_" + kPreparationNames[p];
      write(stem, static_cast<std::uint8_t>(fmu), p, flexarm::fmu::unframeState(d.guid(), bytes.data(), bytes.size()));
      if (p == 3) write(stem + "_raw", static_cast<std::uint8_t>(fmu + kFmus), p, bytes);
    }
  }
  std::printf("seeds written to %s\n", folder.c_str());
  return 0;
}
