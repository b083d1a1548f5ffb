#pragma once
// Compiled-code cache of generated C (issue 16, item 3): a private per-user directory (0700,
// owned by the user, not a link), objects loaded only when their recorded manifest (a hash of
// every source and header of the folder, and the exact compile flags) matches the code and
// flags asked for now; objects are built under unique temporary names and renamed into place.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "jit/c_compiler.hpp"

namespace loong::jit {

// The user's private cache directory for `leaf` (e.g. "solvers"): $LOONG_CACHE_DIR/<leaf>, else
// $XDG_CACHE_HOME/loong/<leaf>, else $HOME/.cache/loong/<leaf>, else <temp>/loong-<uid>/<leaf>.
// Created with mode 0700 where missing. Throws std::runtime_error when the directory (or the
// loong directory above it) is a symbolic link, not a directory, owned by another user, or
// open to group or others (a cache others can write is code they can make us run).
std::filesystem::path private_cache_dir(const std::string& leaf);

// Throws unless `dir` is a real directory owned by this user with no group/other permissions.
void require_private_dir(const std::filesystem::path& dir);

// FNV-1a 64 over the name, size and bytes of every .c and .h file of `dir` (sorted by name):
// the recorded source hash (detects stale or changed sources; the protection against others is
// the private directory, not this hash).
std::uint64_t hash_source_folder(const std::filesystem::path& dir);

// The compiler and flags compile_shared_object would use for `options` (everything but the
// file names), sanitizer flags of a sanitizer build included.
std::string compile_flags(const CompileOptions& options);

// <build_dir>/<stem>-<16 hex of hash(sources, flags)>.so, compiled from `sources` with
// `options` unless an object with a matching manifest (<so>.manifest: source hash, flags and
// the hash of the object's own bytes) is there; returns its path. The object and its manifest are written under unique temporary
// names and renamed, so concurrent processes never load a half-written object.
std::filesystem::path cached_shared_object(const std::vector<std::filesystem::path>& sources,
                                           const std::filesystem::path& source_dir,
                                           const std::filesystem::path& build_dir,
                                           const std::string& stem, const CompileOptions& options);

// A fresh unique name beside `path`: <path>.tmp-<pid>-<counter>-<random hex>.
std::filesystem::path unique_temp_path(const std::filesystem::path& path);

}  // namespace loong::jit
