#!/usr/bin/env bash
# A private PostgreSQL cluster for the tests (and .ci/run): initdb into DIR, a server on
# 127.0.0.1 at a free port, as an unprivileged user (the server refuses root).
#
#   scripts/pg-cluster.sh start DIR   # prints the study URI; writes DIR/env
#   scripts/pg-cluster.sh stop DIR    # stops the server and removes DIR
#   scripts/pg-cluster.sh bindir      # where the server programs are (exit 1: not installed)
#
# DIR/env holds PAIRLAB_TEST_PG_URI (no password in it) and PGPASSFILE (the password, mode
# 600), the libpq conventions PairLab follows: source it, or read it as the tests do.
# PAIRLAB_PG_BIN overrides where initdb, pg_ctl and postgres are looked for. Without them
# start exits 3, or with PAIRLAB_PG_ALLOW_MISSING=1 writes the reason to DIR/env and exits 0.
# PAIRLAB_PG_FSYNC=on keeps fsync on, as on a lab server (the tests run without it).
set -euo pipefail

bindir() {
  if [[ -n "${PAIRLAB_PG_BIN:-}" ]]; then
    [[ -x "$PAIRLAB_PG_BIN/initdb" ]] && echo "$PAIRLAB_PG_BIN" && return 0
    return 1
  fi
  local d
  for d in $(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V -r); do
    if [[ -x "$d/initdb" && -x "$d/pg_ctl" && -x "$d/postgres" ]]; then
      echo "$d"
      return 0
    fi
  done
  if command -v initdb >/dev/null && command -v pg_ctl >/dev/null; then
    dirname "$(command -v initdb)"
    return 0
  fi
  return 1
}

# Who runs the server: ourselves, or (as root) the postgres or nobody account.
server_user() {
  if [[ $(id -u) -ne 0 ]]; then
    id -un
  elif id postgres >/dev/null 2>&1; then
    echo postgres
  else
    echo nobody
  fi
}

as_server() {
  local user=$1
  shift
  if [[ "$user" == "$(id -un)" ]]; then
    "$@"
  else
    runuser -u "$user" -- "$@"
  fi
}

free_port() {
  local port
  for _ in $(seq 1 200); do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  echo "pg-cluster: no free port found on 127.0.0.1" >&2
  return 1
}

start() {
  local dir=$1 bin user port password
  if ! bin=$(bindir); then
    local reason="the PostgreSQL server programs are not installed (scripts/install-deps.sh installs them)"
    echo "pg-cluster: $reason" >&2
    # For a test fixture: note it, so every test that needed the server skips saying why.
    if [[ "${PAIRLAB_PG_ALLOW_MISSING:-0}" == "1" ]]; then
      mkdir -p "$dir"
      echo "PAIRLAB_TEST_PG_UNAVAILABLE=$reason" >"$dir/env"
      exit 0
    fi
    exit 3
  fi
  [[ -d "$dir" ]] && stop "$dir" >/dev/null 2>&1 || true
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  user=$(server_user)
  # The cluster itself lives under /tmp: DIR may be below a folder the server's user cannot
  # enter (a build tree in /root). DIR keeps the handle: env, pgpass, root.
  local root
  root=$(mktemp -d /tmp/pairlab-pg.XXXXXX)
  chmod 755 "$root"
  echo "$root" >"$dir/root"
  mkdir -p "$root/data" "$root/run"
  chmod 700 "$root/data"
  password=$(head -c 18 /dev/urandom | base64 | tr -d '/+=')
  printf '%s\n' "$password" >"$root/password"
  chown -R "$user" "$root/data" "$root/run" "$root/password"
  as_server "$user" "$bin/initdb" -D "$root/data" -U pairlab_admin --pwfile="$root/password" \
    --auth-local=scram-sha-256 --auth-host=scram-sha-256 --encoding=UTF8 --locale=C.UTF-8 \
    >"$dir/initdb.log" 2>&1 || {
    cat "$dir/initdb.log" >&2
    exit 1
  }
  rm -f "$root/password"
  local tries=0
  while :; do
    port=$(free_port)
    if as_server "$user" "$bin/pg_ctl" -D "$root/data" -l "$root/run/server.log" -w -t 60 \
      -o "-c listen_addresses=127.0.0.1 -p $port -c unix_socket_directories=$root/run \
          -c fsync=${PAIRLAB_PG_FSYNC:-off} -c max_connections=200 -c shared_buffers=32MB" start >/dev/null; then
      break
    fi
    tries=$((tries + 1))
    if ((tries >= 3)); then
      cat "$root/run/server.log" >&2
      exit 1
    fi
  done
  umask 077
  printf '127.0.0.1:%s:*:pairlab_admin:%s\n' "$port" "$password" >"$dir/pgpass"
  local uri="postgresql://pairlab_admin@127.0.0.1:$port/postgres"
  {
    echo "PAIRLAB_TEST_PG_URI=$uri"
    echo "PGPASSFILE=$dir/pgpass"
  } >"$dir/env"
  echo "$user" >"$dir/user"
  echo "$uri"
}

stop() {
  local dir=$1 bin user root
  [[ -d "$dir" ]] || return 0
  root=$(cat "$dir/root" 2>/dev/null || true)
  if [[ -n "$root" && -f "$root/data/postmaster.pid" ]] && bin=$(bindir); then
    user=$(cat "$dir/user" 2>/dev/null || server_user)
    as_server "$user" "$bin/pg_ctl" -D "$root/data" -m fast -w stop >/dev/null 2>&1 || true
  fi
  [[ -n "$root" && "$root" == /tmp/pairlab-pg.* ]] && rm -rf "$root"
  rm -rf "$dir"
}

case "${1:-}" in
  start) start "${2:?usage: pg-cluster.sh start DIR}" ;;
  stop) stop "${2:?usage: pg-cluster.sh stop DIR}" ;;
  bindir) bindir ;;
  *)
    echo "usage: pg-cluster.sh start|stop DIR, or pg-cluster.sh bindir" >&2
    exit 2
    ;;
esac
