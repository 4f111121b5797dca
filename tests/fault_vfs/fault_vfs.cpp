// The fault VFS (fault_vfs.h). Each file of ours is the unix VFS's file placed right after a
// small header, so locking, WAL shared memory and mmap stay the unix VFS's own code (and its
// per-inode lock bookkeeping is shared with connections that use the default VFS).
#include "tests/fault_vfs/fault_vfs.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace pairlab::fault_vfs {
namespace {

struct State {
  std::mutex mutex;
  bool armed = false;
  Plan plan;
  long long remaining = 0;  // writes left before an "after" fault starts
  long long passed = 0;
  long long refused = 0;
};

State& state() {
  static State s;
  return s;
}

sqlite3_vfs* g_real = nullptr;  // set once, before g_installed
std::atomic<bool> g_installed{false};
sqlite3_vfs g_vfs{};
sqlite3_io_methods g_methods[3]{};  // by the unix file's iVersion (1..3)

struct FaultFile {
  sqlite3_file base;
  sqlite3_file* real;
};

sqlite3_file* real_of(sqlite3_file* file) {
  return reinterpret_cast<FaultFile*>(file)->real;
}

// SQLITE_OK when the write may go ahead, else the code the disk would give.
int refusal(sqlite3_file* real, int amount, sqlite3_int64 offset) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  bool failing = false;
  if (s.armed) {
    if (!s.plan.while_exists.empty()) {
      failing = ::access(s.plan.while_exists.c_str(), F_OK) == 0;
    } else if (s.remaining > 0) {
      --s.remaining;
    } else {
      failing = true;
    }
  }
  if (failing && s.plan.fault == Fault::Full) {
    // A full disk still lets a program overwrite the blocks it already has.
    sqlite3_int64 size = 0;
    if (real->pMethods->xFileSize(real, &size) == SQLITE_OK && offset + amount <= size) {
      failing = false;
    }
  }
  if (!failing) {
    ++s.passed;
    return SQLITE_OK;
  }
  ++s.refused;
  return s.plan.fault == Fault::Full ? SQLITE_FULL : SQLITE_IOERR_WRITE;
}

int x_close(sqlite3_file* f) {
  return real_of(f)->pMethods->xClose(real_of(f));
}
int x_read(sqlite3_file* f, void* data, int amount, sqlite3_int64 offset) {
  return real_of(f)->pMethods->xRead(real_of(f), data, amount, offset);
}
int x_write(sqlite3_file* f, const void* data, int amount, sqlite3_int64 offset) {
  if (const int rc = refusal(real_of(f), amount, offset); rc != SQLITE_OK) return rc;
  return real_of(f)->pMethods->xWrite(real_of(f), data, amount, offset);
}
int x_truncate(sqlite3_file* f, sqlite3_int64 size) {
  return real_of(f)->pMethods->xTruncate(real_of(f), size);
}
int x_sync(sqlite3_file* f, int flags) {
  return real_of(f)->pMethods->xSync(real_of(f), flags);
}
int x_file_size(sqlite3_file* f, sqlite3_int64* size) {
  return real_of(f)->pMethods->xFileSize(real_of(f), size);
}
int x_lock(sqlite3_file* f, int level) {
  return real_of(f)->pMethods->xLock(real_of(f), level);
}
int x_unlock(sqlite3_file* f, int level) {
  return real_of(f)->pMethods->xUnlock(real_of(f), level);
}
int x_check_reserved_lock(sqlite3_file* f, int* out) {
  return real_of(f)->pMethods->xCheckReservedLock(real_of(f), out);
}
int x_file_control(sqlite3_file* f, int op, void* arg) {
  return real_of(f)->pMethods->xFileControl(real_of(f), op, arg);
}
int x_sector_size(sqlite3_file* f) {
  return real_of(f)->pMethods->xSectorSize(real_of(f));
}
int x_device_characteristics(sqlite3_file* f) {
  return real_of(f)->pMethods->xDeviceCharacteristics(real_of(f));
}
int x_shm_map(sqlite3_file* f, int region, int size, int extend, void volatile** out) {
  return real_of(f)->pMethods->xShmMap(real_of(f), region, size, extend, out);
}
int x_shm_lock(sqlite3_file* f, int offset, int n, int flags) {
  return real_of(f)->pMethods->xShmLock(real_of(f), offset, n, flags);
}
void x_shm_barrier(sqlite3_file* f) {
  real_of(f)->pMethods->xShmBarrier(real_of(f));
}
int x_shm_unmap(sqlite3_file* f, int delete_flag) {
  return real_of(f)->pMethods->xShmUnmap(real_of(f), delete_flag);
}
int x_fetch(sqlite3_file* f, sqlite3_int64 offset, int amount, void** out) {
  return real_of(f)->pMethods->xFetch(real_of(f), offset, amount, out);
}
int x_unfetch(sqlite3_file* f, sqlite3_int64 offset, void* page) {
  return real_of(f)->pMethods->xUnfetch(real_of(f), offset, page);
}

void fill_methods() {
  for (int version = 1; version <= 3; ++version) {
    sqlite3_io_methods& m = g_methods[version - 1];
    m.iVersion = version;
    m.xClose = x_close;
    m.xRead = x_read;
    m.xWrite = x_write;
    m.xTruncate = x_truncate;
    m.xSync = x_sync;
    m.xFileSize = x_file_size;
    m.xLock = x_lock;
    m.xUnlock = x_unlock;
    m.xCheckReservedLock = x_check_reserved_lock;
    m.xFileControl = x_file_control;
    m.xSectorSize = x_sector_size;
    m.xDeviceCharacteristics = x_device_characteristics;
    if (version >= 2) {
      m.xShmMap = x_shm_map;
      m.xShmLock = x_shm_lock;
      m.xShmBarrier = x_shm_barrier;
      m.xShmUnmap = x_shm_unmap;
    }
    if (version >= 3) {
      m.xFetch = x_fetch;
      m.xUnfetch = x_unfetch;
    }
  }
}

int v_open(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* out_flags) {
  auto* ours = reinterpret_cast<FaultFile*>(file);
  ours->real = reinterpret_cast<sqlite3_file*>(ours + 1);
  ours->real->pMethods = nullptr;
  const int rc = g_real->xOpen(g_real, name, ours->real, flags, out_flags);
  // SQLite closes a file whose methods are set even when opening failed, so mirror the unix
  // file's methods exactly.
  const sqlite3_io_methods* real_methods = ours->real->pMethods;
  ours->base.pMethods =
      real_methods ? &g_methods[std::min(std::max(real_methods->iVersion, 1), 3) - 1] : nullptr;
  return rc;
}
int v_delete(sqlite3_vfs*, const char* name, int sync_dir) {
  return g_real->xDelete(g_real, name, sync_dir);
}
int v_access(sqlite3_vfs*, const char* name, int flags, int* out) {
  return g_real->xAccess(g_real, name, flags, out);
}
int v_full_pathname(sqlite3_vfs*, const char* name, int size, char* out) {
  return g_real->xFullPathname(g_real, name, size, out);
}
void* v_dl_open(sqlite3_vfs*, const char* name) {
  return g_real->xDlOpen(g_real, name);
}
void v_dl_error(sqlite3_vfs*, int size, char* out) {
  g_real->xDlError(g_real, size, out);
}
void (*v_dl_sym(sqlite3_vfs*, void* handle, const char* symbol))(void) {
  return g_real->xDlSym(g_real, handle, symbol);
}
void v_dl_close(sqlite3_vfs*, void* handle) {
  g_real->xDlClose(g_real, handle);
}
int v_randomness(sqlite3_vfs*, int size, char* out) {
  return g_real->xRandomness(g_real, size, out);
}
int v_sleep(sqlite3_vfs*, int microseconds) {
  return g_real->xSleep(g_real, microseconds);
}
int v_current_time(sqlite3_vfs*, double* out) {
  return g_real->xCurrentTime(g_real, out);
}
int v_get_last_error(sqlite3_vfs*, int size, char* out) {
  return g_real->xGetLastError(g_real, size, out);
}
int v_current_time_int64(sqlite3_vfs*, sqlite3_int64* out) {
  return g_real->xCurrentTimeInt64(g_real, out);
}
int v_set_system_call(sqlite3_vfs*, const char* name, sqlite3_syscall_ptr call) {
  return g_real->xSetSystemCall(g_real, name, call);
}
sqlite3_syscall_ptr v_get_system_call(sqlite3_vfs*, const char* name) {
  return g_real->xGetSystemCall(g_real, name);
}
const char* v_next_system_call(sqlite3_vfs*, const char* name) {
  return g_real->xNextSystemCall(g_real, name);
}

long long parse_count(const std::string& text, const std::string& value) {
  long long n = -1;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  if (ec != std::errc() || end != value.data() + value.size() || n < 0) {
    throw std::invalid_argument("'" + text + "': '" + value +
                                "' is not a number of writes (0, 1, 2, ...)");
  }
  return n;
}

}  // namespace

Plan parse_plan(const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string value = colon == std::string::npos ? std::string() : text.substr(colon + 1);
  Plan plan;
  std::string when;
  if (kind.rfind("full-", 0) == 0) {
    plan.fault = Fault::Full;
    when = kind.substr(5);
  } else if (kind.rfind("ioerr-", 0) == 0) {
    plan.fault = Fault::IoError;
    when = kind.substr(6);
  }
  if (colon == std::string::npos || (when != "after" && when != "while") || value.empty()) {
    throw std::invalid_argument("'" + text +
                                "' is not a fault plan (full-after:N, ioerr-after:N, "
                                "full-while:PATH or ioerr-while:PATH)");
  }
  if (when == "after") {
    plan.after_writes = parse_count(text, value);
  } else {
    plan.while_exists = value;
  }
  return plan;
}

void install() {
  static std::once_flag once;
  std::call_once(once, [] {
    g_real = sqlite3_vfs_find("unix");
    if (!g_real) throw std::runtime_error("SQLite has no \"unix\" VFS to build the fault VFS on");
    fill_methods();
    g_vfs.iVersion = std::min(g_real->iVersion, 3);
    g_vfs.szOsFile = static_cast<int>(sizeof(FaultFile)) + g_real->szOsFile;
    g_vfs.mxPathname = g_real->mxPathname;
    g_vfs.zName = kName;
    g_vfs.xOpen = v_open;
    g_vfs.xDelete = v_delete;
    g_vfs.xAccess = v_access;
    g_vfs.xFullPathname = v_full_pathname;
    g_vfs.xDlOpen = v_dl_open;
    g_vfs.xDlError = v_dl_error;
    g_vfs.xDlSym = v_dl_sym;
    g_vfs.xDlClose = v_dl_close;
    g_vfs.xRandomness = v_randomness;
    g_vfs.xSleep = v_sleep;
    g_vfs.xCurrentTime = v_current_time;
    g_vfs.xGetLastError = v_get_last_error;
    if (g_vfs.iVersion >= 2) g_vfs.xCurrentTimeInt64 = v_current_time_int64;
    if (g_vfs.iVersion >= 3) {
      g_vfs.xSetSystemCall = v_set_system_call;
      g_vfs.xGetSystemCall = v_get_system_call;
      g_vfs.xNextSystemCall = v_next_system_call;
    }
    if (sqlite3_vfs_register(&g_vfs, /*makeDflt=*/1) != SQLITE_OK) {
      throw std::runtime_error("SQLite refused to register the fault VFS");
    }
    g_installed = true;
  });
}

bool installed() {
  return g_installed.load();
}

void arm(const Plan& plan) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  s.plan = plan;
  s.remaining = plan.after_writes;
  s.armed = true;
}

void disarm() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  s.armed = false;
}

long long writes_passed() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  return s.passed;
}

long long writes_refused() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  return s.refused;
}

std::vector<std::string> environment(const std::string& plan) {
  std::vector<std::string> env{"LD_PRELOAD=" PAIRLAB_FAULT_VFS_PRELOAD,
                               "PAIRLAB_FAULT_VFS=" + plan};
  // gcc's ASan runtime is a shared library that wants to be loaded first; ours is harmless
  // before it (clang links its runtime into the program, where the check does not apply).
  const char* asan = std::getenv("ASAN_OPTIONS");
  env.push_back(std::string("ASAN_OPTIONS=") + (asan && *asan ? std::string(asan) + ":" : "") +
                "verify_asan_link_order=0");
  return env;
}

}  // namespace pairlab::fault_vfs
