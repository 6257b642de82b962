// md_gen: the build-time generator of one FMU's modelDescription.xml and documentation/index.html,
// from the same variable table the FMU binary is compiled with (so the two cannot disagree). It refuses to
// write a description that breaks an FMI 2.0 rule or, when the schema folder exists, the XSD.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "common/build_version.hpp"
#include "fmu/documentation.hpp"
#include "fmu/fmu_definition.hpp"
#include "modelDescription/rules.hpp"
#include "modelDescription/writer.hpp"
#include "modelDescription/xsd_check.hpp"

namespace {

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::filesystem::path out, schema;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--out") out = argv[i + 1];
      else if (flag == "--schema") schema = argv[i + 1];
      else throw std::runtime_error("unknown option " + flag);
    }
    if (out.empty()) throw std::runtime_error("usage: md_gen --out DIR [--schema FMI2_XSD_DIR]");
    const auto& definition = flexarm::fmu::thisFmu();
    // The files name the version and commit they were built from; the binary does not carry it,
    // and the GUID does not hash it (modelDescription/guid.cpp), so both agree across commits.
    flexarm::md::ModelDescription description = definition.description();
    description.generationTool = std::string("flexarm ") + flexarm::buildVersion();
    const auto findings = flexarm::md::checkRules(description, {.strictUniqueValueReferences = true});
    if (!flexarm::md::passes(findings)) {
      std::cerr << "md_gen: " << definition.modelIdentifier() << " breaks FMI 2.0 rules:\n"
                << flexarm::md::formatFindings(findings);
      return 1;
    }
    const std::string xml = flexarm::md::writeModelDescriptionXml(description);
    if (!schema.empty()) {
      if (std::filesystem::exists(schema / "fmi2ModelDescription.xsd")) {
        const auto errors = flexarm::md::validateAgainstSchema(xml, schema);
        if (!errors.empty()) {
          std::cerr << "md_gen: " << definition.modelIdentifier() << " fails the FMI 2.0 XSD:\n";
          for (const auto& e : errors) std::cerr << "  " << e << "\n";
          return 1;
        }
      } else {
        std::cout << "md_gen: schema folder " << schema << " not found: XSD validation skipped\n";
      }
    }
    writeFile(out / "modelDescription.xml", xml);
    writeFile(out / "documentation" / "index.html", flexarm::fmu::documentationPage(definition, description));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "md_gen: " << e.what() << "\n";
    return 1;
  }
}
