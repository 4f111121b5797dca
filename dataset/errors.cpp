#include "dataset/errors.h"

#include <cerrno>
#include <system_error>

namespace pairlab {

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::RefusedInput:
      return "refused input";
    case ErrorKind::Usage:
      return "usage";
    case ErrorKind::Disk:
      return "disk";
    case ErrorKind::Server:
      return "server";
    case ErrorKind::Device:
      return "device";
    case ErrorKind::Internal:
      return "internal";
  }
  return "internal";
}

bool is_environment(ErrorKind kind) {
  return kind == ErrorKind::Disk || kind == ErrorKind::Server || kind == ErrorKind::Device;
}

ErrorKind kind_of_errno(int error) {
  switch (error) {
    case ENOSPC:
    case EDQUOT:
    case EIO:
    case EROFS:
    case EFBIG:
      return ErrorKind::Disk;
    default:
      return ErrorKind::RefusedInput;
  }
}

ErrorKind kind_of(const std::exception& e) {
  if (const auto* kinded = dynamic_cast<const Kinded*>(&e)) return kinded->kind();
  if (const auto* failed = dynamic_cast<const std::system_error*>(&e)) {
    return kind_of_errno(failed->code().value());
  }
  if (dynamic_cast<const std::runtime_error*>(&e)) return ErrorKind::RefusedInput;
  if (dynamic_cast<const std::invalid_argument*>(&e)) return ErrorKind::RefusedInput;
  return ErrorKind::Internal;
}

}  // namespace pairlab
