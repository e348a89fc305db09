// SPDX-License-Identifier: MIT
// LD_PRELOAD fault injector: SIGKILLs the process at its Nth write to a file whose path contains a given text,
// so that a test can stop a run inside an HDF5 write (or a checkpoint write) at a chosen system call instead of
// at a random moment.
//
//   KILL_WRITE_MATCH=results.h5   count writes to files whose path contains this (default "results.h5")
//   KILL_AT_WRITE=N               kill at the Nth such write (1-based); 0 or unset: never, just count
//   KILL_WRITE_TORN=1             write the first half of that write's bytes before the kill (a torn write)
//   KILL_WRITE_COUNT=FILE         at exit, write the number of matching writes to FILE.<pid> (to size a sweep;
//                                 one file per process, so that the ranks of an MPI run do not overwrite each other)
//
// write, pwrite, writev, pwritev (and the 64-bit names) are intercepted: Open MPI's OMPIO and HDF5's sec2 driver
// use pwrite/pwritev, std::ofstream uses write/writev.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long count;
static long kill_at = -1;
static int torn;
static const char* match;

static void setup(void) {
  static int done;
  if (done) return;
  done = 1;
  const char* m = getenv("KILL_WRITE_MATCH");
  match = m && *m ? m : "results.h5";
  const char* k = getenv("KILL_AT_WRITE");
  kill_at = k ? atol(k) : 0;
  const char* t = getenv("KILL_WRITE_TORN");
  torn = t && atoi(t) != 0;
}

static int matches(int fd) {
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  return strstr(path, match) != NULL;
}

/// Counts a matching write; returns 1 when this one is to be killed.
static int due(int fd) {
  setup();
  if (!matches(fd)) return 0;
  ++count;
  return kill_at > 0 && count == kill_at;
}

static void die(void) {
  kill(getpid(), SIGKILL);
  _exit(137);  // not reached
}

typedef ssize_t (*write_fn)(int, const void*, size_t);
typedef ssize_t (*pwrite_fn)(int, const void*, size_t, off_t);
typedef ssize_t (*writev_fn)(int, const struct iovec*, int);
typedef ssize_t (*pwritev_fn)(int, const struct iovec*, int, off_t);

/// The next definition of `name` (libc's), looked up once.
#define REAL(name, type)  \
  static type real_##name; \
  if (!real_##name) real_##name = (type)dlsym(RTLD_NEXT, #name)

ssize_t write(int fd, const void* buf, size_t n) {
  REAL(write, write_fn);
  if (due(fd)) {
    if (torn) real_write(fd, buf, n / 2);
    die();
  }
  return real_write(fd, buf, n);
}

static ssize_t do_pwrite(pwrite_fn real, int fd, const void* buf, size_t n,
                         off_t off) {
  if (due(fd)) {
    if (torn) real(fd, buf, n / 2, off);
    die();
  }
  return real(fd, buf, n, off);
}
ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  REAL(pwrite, pwrite_fn);
  return do_pwrite(real_pwrite, fd, buf, n, off);
}
ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  REAL(pwrite64, pwrite_fn);
  return do_pwrite(real_pwrite64, fd, buf, n, off);
}

/// A torn vector write: the first half of the first buffer only.
static ssize_t do_pwritev(pwritev_fn real, int fd, const struct iovec* v,
                          int cnt, off_t off) {
  if (due(fd)) {
    if (torn && cnt > 0) {
      struct iovec half = {v[0].iov_base, v[0].iov_len / 2};
      real(fd, &half, 1, off);
    }
    die();
  }
  return real(fd, v, cnt, off);
}
ssize_t pwritev(int fd, const struct iovec* v, int cnt, off_t off) {
  REAL(pwritev, pwritev_fn);
  return do_pwritev(real_pwritev, fd, v, cnt, off);
}
ssize_t pwritev64(int fd, const struct iovec* v, int cnt, off_t off) {
  REAL(pwritev64, pwritev_fn);
  return do_pwritev(real_pwritev64, fd, v, cnt, off);
}
ssize_t writev(int fd, const struct iovec* v, int cnt) {
  REAL(writev, writev_fn);
  if (due(fd)) {
    if (torn && cnt > 0) {
      struct iovec half = {v[0].iov_base, v[0].iov_len / 2};
      real_writev(fd, &half, 1);
    }
    die();
  }
  return real_writev(fd, v, cnt);
}

__attribute__((destructor)) static void report(void) {
  const char* file = getenv("KILL_WRITE_COUNT");
  if (!file || !*file) return;
  char name[4096];
  snprintf(name, sizeof name, "%s.%ld", file, (long)getpid());
  FILE* f = fopen(name, "w");
  if (!f) return;
  fprintf(f, "%ld\n", count);
  fclose(f);
}
