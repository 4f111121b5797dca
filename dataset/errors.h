// The kinds of failure, so that whoever reports one can say whose it is: the user's input was
// refused, the command line is wrong, the environment failed (the disk, the server, the
// device), or PairLab has a bug. Every library throws one of these where the failure arises;
// the CLI gives each kind its exit code and wording (docs/cli.md), the studio its dialog.
// The kind is a property of the error, not only of its type: a StudyError about a full disk
// (study_failure.h) is still a StudyError for the code that catches those, and a disk failure
// by kind_of().
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace pairlab {

enum class ErrorKind {
  RefusedInput,  // the input (a file, a value, a name) was refused; nothing was changed
  Usage,         // the command line or the call is wrong
  Disk,          // the disk is full, failing or read-only
  Server,        // the PostgreSQL server was lost or refused to go on
  Device,        // the depth sensor or its driver failed
  Internal,      // a bug in PairLab
};

// "refused input", "usage", "disk", "server", "device", "internal"
const char* error_kind_name(ErrorKind kind);
bool is_environment(ErrorKind kind);

// The kind, for any exception that has one: catch std::exception and ask kind_of().
class Kinded {
 public:
  explicit Kinded(ErrorKind kind) : kind_(kind) {}
  virtual ~Kinded() = default;
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

// The kind of `e`: its own when it has one (Kinded), else by its type: a failed system call by
// its errno (kind_of_errno), any other std::runtime_error (StudyError, FormatError, CsvError,
// std::invalid_argument from a library's check of a value) is RefusedInput, and every other
// exception (std::logic_error, std::bad_alloc, ...) Internal.
ErrorKind kind_of(const std::exception& e);

class Error : public std::runtime_error, public Kinded {
 public:
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), Kinded(kind) {}
};

class RefusedInput : public Error {
 public:
  explicit RefusedInput(const std::string& what) : Error(ErrorKind::RefusedInput, what) {}
};

class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(ErrorKind::Usage, what) {}
};

// `kind` is Disk, Server or Device.
class EnvironmentFailed : public Error {
 public:
  EnvironmentFailed(ErrorKind kind, const std::string& what) : Error(kind, what) {}
};

// A promise inside PairLab was broken (a caller passed what it must not); never the user's doing.
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& what) : Error(ErrorKind::Internal, what) {}
};

// The kind of a failed system call's errno: Disk for a full, failing or read-only disk (and a
// file over the process's size limit), RefusedInput otherwise (a path that does not exist, a
// permission: the user's to fix).
ErrorKind kind_of_errno(int error);

}  // namespace pairlab
