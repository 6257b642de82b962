#include "tools/master/zip_writer.hpp"

#include <zip.h>

#include "common/error.hpp"
#include "common/path_text.hpp"
#include "tools/importer/zip_handles.hpp"
#include "tools/importer/unix_file_mode.hpp"

namespace flexarm::master {
namespace {

constexpr zip_uint16_t kDosTimeMidnight = 0;
// DOS dates pack (years since 1980) << 9 | month << 5 | day.
constexpr zip_uint16_t kDosDate1980January1 = (0U << 9) | (1U << 5) | 1U;
constexpr zip_uint32_t kFileMode = importer::unix_mode::kRegularFile | 0644;

[[noreturn]] void cannotWrite(const std::filesystem::path& archive, const std::string& why) {
  throw Error(ErrorCode::Io, "cannot write '" + archive.string() + "': " + why);
}

void addEntry(zip_t* archive, const std::filesystem::path& path, const ZipEntry& entry) {
  // The buffer is read only in zip_close, while the caller's entries still exist.
  importer::zip::Source source(
      zip_source_buffer(archive, entry.contents.data(), entry.contents.size(), 0));
  if (!source) {
    cannotWrite(path, zip_strerror(archive));
  }
  const zip_int64_t index =
      zip_file_add(archive, entry.name.c_str(), source.get(), ZIP_FL_ENC_UTF_8);
  if (index < 0) {
    cannotWrite(path, "entry '" + entry.name + "': " + zip_strerror(archive));
  }
  source.release();  // the archive owns it now
  const auto at = static_cast<zip_uint64_t>(index);
  const zip_int32_t method = entry.deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE;
  if (zip_set_file_compression(archive, at, method, 0) != 0 ||
      zip_file_set_dostime(archive, at, kDosTimeMidnight, kDosDate1980January1, 0) != 0 ||
      zip_file_set_external_attributes(archive, at, 0, ZIP_OPSYS_UNIX, kFileMode << 16) != 0) {
    cannotWrite(path, "entry '" + entry.name + "': " + zip_strerror(archive));
  }
}

}  // namespace

void writeZip(const std::filesystem::path& archive, const std::vector<ZipEntry>& entries) {
  int code = ZIP_ER_OK;
  importer::zip::Archive handle(zip_open(utf8Path(archive).c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code));
  if (!handle) {
    importer::zip::ErrorRecord record(code);
    cannotWrite(archive, record.message());
  }
  for (const ZipEntry& entry : entries) {
    addEntry(handle.get(), archive, entry);
  }
  if (zip_close(handle.get()) != 0) {
    cannotWrite(archive, zip_strerror(handle.get()));  // the handle still owns the archive
  }
  handle.release();  // closed: zip_close freed it
}

}  // namespace flexarm::master
