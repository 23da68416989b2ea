#!/bin/bash
# Runs a command as on a disk that is full: no file it writes may grow past
# KB kilobytes (RLIMIT_FSIZE), and a write past that fails with EFBIG, as
# one past the end of a full disk fails with ENOSPC.
#
#   with_file_size_limit.sh KB COMMAND [ARGS...]
#
# Under mpirun, put it after mpirun (mpirun ... with_file_size_limit.sh KB
# lbdem ...): Open MPI's launcher restores the default signal actions of the
# processes it starts, and SIGXFSZ's default kills them.
set -e
# Ignored, a write past the limit returns EFBIG instead of killing the process.
trap '' XFSZ
ulimit -f "$1"  # in 1024-byte blocks
shift
# Open MPI's start-up without mpirun (singleton) keeps the job's data in a
# shared-memory file that grows past a small limit; PMIx's hash store keeps
# it in memory.
export PMIX_MCA_gds=hash
exec "$@"
