// A closed recording cut down to its records.
//
// OpenNI2's recorder (Debian's libopenni2 2.2.0.33) leaves every file it closes about twice the
// size of its records: on close it means to cut the file at its last record, but XnLib's
// xnOSTruncateFile64 calls ftruncate(fd, position + position), so the file grows instead and
// the end record is followed by as many zero bytes as come before it. Those bytes are no part
// of the recording (OpenNI2's player stops at the end record); on a disk that keeps files
// sparse they are a hole, but `ls`, quotas on apparent size, tar, zip, rsync without -S and
// any copy to a disk without holes (a FAT/exFAT drive, most cloud folders) count or write them.
#pragma once

#include <cstddef>
#include <filesystem>

namespace pairlab::capture {

// When `file` ends with OpenNI2's end record followed only by zero bytes, cuts it right after
// the end record and returns the bytes removed; otherwise leaves it as it is and returns 0.
// Every byte the records hold stays where it is (the cut is one ftruncate: a kill leaves the
// file either as it was or cut, and both play every frame), so the file is never rewritten or
// replaced. Never throws: a file that cannot be cut plays as it is.
std::size_t trim_closed_recording(const std::filesystem::path& file) noexcept;

// The closed recording's bytes and its name on disk (fsync of the file, then of its folder):
// OpenNI2's recorder only closes the file, so a take acknowledged with its depth could lose it
// to a power cut within the kernel's writeback window. Never throws: a disk that cannot sync
// leaves the file as the kernel has it.
void sync_closed_recording(const std::filesystem::path& file) noexcept;

}  // namespace pairlab::capture
