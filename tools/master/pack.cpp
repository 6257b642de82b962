#include "tools/master/pack.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <system_error>

#include "common/error.hpp"
#include "tools/master/flexarm_annotations.hpp"
#include "tools/master/package_annotations.hpp"
#include "tools/master/system_package.hpp"
#include "tools/master/zip_writer.hpp"
#include "tools/ssp/source_rewrite.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::master {
namespace {

namespace fs = std::filesystem;

constexpr const char* kResourceFolder = "resources/";

// The file's name as an entry every unzip tool writes the same way: characters outside
// [A-Za-z0-9._-] become '_', so no entry needs escaping in a URI or on any file system.
std::string portableName(const fs::path& file) {
  std::string name = file.filename().string();
  for (char& c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) == 0 && c != '.' && c != '_' && c != '-') {
      c = '_';
    }
  }
  return name;
}

// The same file reached by two spellings ("a/../x.fmu", a link) is packed once.
fs::path identity(const fs::path& file) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(file, error);
  return error ? file : canonical;
}

// One entry under resources/ per distinct file, named after it, clashes numbered.
class ResourceNames {
 public:
  const std::string& entryFor(const fs::path& file) {
    const fs::path key = identity(file);
    if (const auto found = byFile_.find(key); found != byFile_.end()) {
      return found->second;
    }
    const fs::path base = portableName(file);
    std::string name = kResourceFolder + base.string();
    for (int n = 2; taken_.count(name) != 0; ++n) {
      name = kResourceFolder + base.stem().string() + "_" + std::to_string(n) +
             base.extension().string();
    }
    taken_.insert(name);
    entries_.push_back({name, file});
    return byFile_.emplace(key, name).first->second;
  }

  std::vector<PackedEntry> sortedEntries() const {
    std::vector<PackedEntry> sorted = entries_;
    std::sort(sorted.begin(), sorted.end(),
              [](const PackedEntry& a, const PackedEntry& b) { return a.name < b.name; });
    return sorted;
  }

 private:
  std::map<fs::path, std::string> byFile_;
  std::set<std::string> taken_;
  std::vector<PackedEntry> entries_;
};

std::string readBytes(const fs::path& file, const std::string& owner) {
  std::error_code error;
  std::ifstream stream;
  if (fs::is_regular_file(file, error)) {
    stream.open(file, std::ios::binary);
  }
  if (!stream.is_open()) {
    throw Error(ErrorCode::Io, owner + ": '" + file.string() + "' is not a file that can be read");
  }
  std::string bytes{std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
  if (stream.bad()) {
    throw Error(ErrorCode::Io, owner + ": '" + file.string() + "' cannot be read");
  }
  return bytes;
}

void refuseOwnInput(const fs::path& output, const fs::path& input) {
  std::error_code error;
  if (fs::equivalent(output, input, error) && !error) {
    throw Error(ErrorCode::InvalidArgument,
                "pack: the output '" + output.string() + "' is one of its own inputs ('" +
                    input.string() + "'); choose another file with -o");
  }
}

// Every source of the structure mapped to its entry, and who references each entry (messages).
struct Plan {
  ssp::SourceReplacements replacements;
  ResourceNames resources;
  std::map<std::string, std::string> owners;  // entry -> what references it, for messages
};

void planSource(Plan& plan, const std::string& owner, const std::string& sourceText,
                const fs::path& source) {
  const std::string& entry = plan.resources.entryFor(source);
  plan.replacements.emplace(sourceText, entry);
  plan.owners.emplace(entry, owner + " source '" + sourceText + "'");
}

}  // namespace

PackReport packSystem(const fs::path& ssdFile, const fs::path& output) {
  refuseOwnInput(output, ssdFile);
  if (isSystemPackage(ssdFile)) {
    throw Error(ErrorCode::InvalidArgument,
                "pack: '" + ssdFile.string() + "' is a package already; pack takes an .ssd");
  }
  if (!isSystemPackage(output)) {
    throw Error(ErrorCode::InvalidArgument,
                "pack: the output '" + output.string() +
                    "' must be named *.ssp, which is how 'flexarm run' knows a package");
  }
  const ssp::SystemStructure structure = ssp::readSystemStructure(ssdFile);
  const FlexarmAnnotations annotations = readFlexarmAnnotations(ssdFile);
  Plan plan;
  for (const ssp::SourceReference& source : structure.sources) {
    planSource(plan, source.owner, source.text, source.file);
  }

  PackReport report;
  report.output = output;
  report.entries.push_back({kDefaultSystemEntry, ssdFile});
  const std::vector<PackedEntry> resources = plan.resources.sortedEntries();
  report.entries.insert(report.entries.end(), resources.begin(), resources.end());

  std::vector<ZipEntry> entries;
  const ssp::xml::Document document = ssp::xml::readFile(ssdFile);
  ssp::rewriteSources(document.get(), plan.replacements, ssdFile);
  PortableSettings portable;
  portable.stepSize = annotations.stepSize.value_or(portable.stepSize);
  makeAnnotationsPortable(document.get(), portable, ssdFile);
  entries.push_back({kDefaultSystemEntry, ssp::serialiseDocument(document.get(), ssdFile), true});
  for (const PackedEntry& resource : resources) {
    refuseOwnInput(output, resource.from);
    const bool isFmu = resource.from.extension() == ".fmu";  // a zip already: stored as it is
    entries.push_back(
        {resource.name, readBytes(resource.from, plan.owners.at(resource.name)), !isFmu});
  }
  writeZip(output, entries);
  return report;
}

}  // namespace flexarm::master
