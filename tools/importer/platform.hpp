#pragma once
// The FMI 2.0 platform folders (section 2.3, "binaries/<platform>/<modelIdentifier><suffix>"):
// the one this program loads binaries from, and every folder the checker knows. FMI 2.0 names
// only the x86 platforms (win32, win64, linux32, linux64, darwin32, darwin64); since 2.0.4 it
// refers other platforms to the FMI 3.0 platform tuples, so 64-bit ARM Linux is "aarch64-linux"
// (docs/platforms.md has the sources and what FMPy, fmusim and OMSimulator load).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace flexarm::importer {

// What a binary of a platform is: the file suffix and the machine its header must name.
enum class BinaryFormat { Elf, PortableExecutable, MachO };

struct PlatformFolder {
  std::string_view name;    // the folder under binaries/
  std::string_view suffix;  // ".so", ".dll", ".dylib"
  BinaryFormat format;
  std::uint16_t machine;    // ELF e_machine or PE Machine; 0 when not checked (Mach-O)
  bool is64Bit;
};

inline constexpr std::array<PlatformFolder, 8> kPlatformFolders{{
    {"linux64", ".so", BinaryFormat::Elf, 62, true},                        // EM_X86_64
    {"linux32", ".so", BinaryFormat::Elf, 3, false},                        // EM_386
    {"aarch64-linux", ".so", BinaryFormat::Elf, 183, true},                 // EM_AARCH64
    {"win64", ".dll", BinaryFormat::PortableExecutable, 0x8664, true},      // IMAGE_FILE_MACHINE_AMD64
    {"win32", ".dll", BinaryFormat::PortableExecutable, 0x014c, false},     // IMAGE_FILE_MACHINE_I386
    {"darwin64", ".dylib", BinaryFormat::MachO, 0, true},
    {"darwin32", ".dylib", BinaryFormat::MachO, 0, false},
    {"aarch64-darwin", ".dylib", BinaryFormat::MachO, 0, true},
}};

// The platform this program was compiled for: the only folder whose binaries it can load.
#if defined(_WIN64)
inline constexpr std::string_view kHostPlatform = "win64";
inline constexpr std::string_view kSharedLibrarySuffix = ".dll";
#elif defined(__linux__) && defined(__aarch64__)
inline constexpr std::string_view kHostPlatform = "aarch64-linux";
inline constexpr std::string_view kSharedLibrarySuffix = ".so";
#elif defined(__linux__) && defined(__x86_64__)
inline constexpr std::string_view kHostPlatform = "linux64";
inline constexpr std::string_view kSharedLibrarySuffix = ".so";
#else
#error "flexarm: no FMI 2.0 platform folder is defined for this target (tools/importer/platform.hpp)"
#endif

// FMI 3.0 names the binaries' folders by platform tuple, <arch>-<sys> (FMI 3.0 section 2.5.1.4.1):
// the one of this program, where an FMI 3.0 FMU's binary for it lies.
#if defined(_WIN64)
inline constexpr std::string_view kHostPlatformTuple = "x86_64-windows";
#elif defined(__linux__) && defined(__aarch64__)
inline constexpr std::string_view kHostPlatformTuple = "aarch64-linux";
#elif defined(__linux__) && defined(__x86_64__)
inline constexpr std::string_view kHostPlatformTuple = "x86_64-linux";
#endif

// The platform tuples of FMI 3.0 section 2.5.1.4.1 (<arch>-<sys>, arch aarch32, aarch64, x86,
// x86_64; sys darwin, linux, windows), each with what its binaries are.
inline constexpr std::array<PlatformFolder, 10> kFmi3PlatformTuples{{
    {"x86_64-linux", ".so", BinaryFormat::Elf, 62, true},                    // EM_X86_64
    {"x86-linux", ".so", BinaryFormat::Elf, 3, false},                       // EM_386
    {"aarch64-linux", ".so", BinaryFormat::Elf, 183, true},                  // EM_AARCH64
    {"aarch32-linux", ".so", BinaryFormat::Elf, 40, false},                  // EM_ARM
    {"x86_64-windows", ".dll", BinaryFormat::PortableExecutable, 0x8664, true},
    {"x86-windows", ".dll", BinaryFormat::PortableExecutable, 0x014c, false},
    {"aarch64-windows", ".dll", BinaryFormat::PortableExecutable, 0xaa64, true},  // IMAGE_FILE_MACHINE_ARM64
    {"aarch32-windows", ".dll", BinaryFormat::PortableExecutable, 0x01c4, false}, // IMAGE_FILE_MACHINE_ARMNT
    {"x86_64-darwin", ".dylib", BinaryFormat::MachO, 0, true},
    {"aarch64-darwin", ".dylib", BinaryFormat::MachO, 0, true},
}};

// A platform tuple of FMI 3.0 by name, or nullptr.
constexpr const PlatformFolder* findFmi3PlatformTuple(std::string_view name) {
  for (const PlatformFolder& folder : kFmi3PlatformTuples) {
    if (folder.name == name) return &folder;
  }
  return nullptr;
}

// "binaries/<tuple>/<modelIdentifier><suffix>", the entry of the FMI 3.0 binary this program loads.
inline std::string hostFmi3BinaryEntryName(const std::string& modelIdentifier) {
  return "binaries/" + std::string(kHostPlatformTuple) + "/" + modelIdentifier + std::string(kSharedLibrarySuffix);
}

// A known platform folder by name, or nullptr.
constexpr const PlatformFolder* findPlatformFolder(std::string_view name) {
  for (const PlatformFolder& folder : kPlatformFolders) {
    if (folder.name == name) return &folder;
  }
  return nullptr;
}

// "binaries/<folder>/<modelIdentifier><suffix>", the archive entry of a platform's binary.
inline std::string binaryEntryName(const PlatformFolder& folder, const std::string& modelIdentifier) {
  return "binaries/" + std::string(folder.name) + "/" + modelIdentifier + std::string(folder.suffix);
}

// The entry of the binary this program loads.
inline std::string hostBinaryEntryName(const std::string& modelIdentifier) {
  return "binaries/" + std::string(kHostPlatform) + "/" + modelIdentifier + std::string(kSharedLibrarySuffix);
}

}  // namespace flexarm::importer
