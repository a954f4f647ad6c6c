#pragma once
/// \file Small file utilities of the results store: SHA-256, atomic writes, safe names.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace officebot::lab {

/// SHA-256 of bytes, as 64 lowercase hex digits (FIPS 180-4).
[[nodiscard]] std::string sha256_hex(std::string_view bytes);
/// SHA-256 of a file's bytes; throws std::runtime_error when it cannot be read.
[[nodiscard]] std::string sha256_file(const std::filesystem::path& path);

/// The whole file; throws std::runtime_error when it cannot be read.
[[nodiscard]] std::string read_text(const std::filesystem::path& path);
/// Writes to a temporary file in the same folder (same file system), flushes, then renames it
/// over `path`: a reader sees the old file or the whole new one, never half of it.
void write_atomically(const std::filesystem::path& path, std::string_view bytes);

/// A name usable as one path component of the results store: 1-100 characters of
/// [A-Za-z0-9._@=,+-], not starting with '.' (so never "." or ".."), no '/'.
[[nodiscard]] bool is_safe_name(std::string_view name);
/// A relative path of safe names joined by '/' (an artefact inside a run folder).
[[nodiscard]] bool is_safe_relative_path(std::string_view path);

}  // namespace officebot::lab
