#!/usr/bin/env bash
# A real Slurm: a one-node cluster on localhost (its own munged, slurmctld and slurmd, a generated
# slurm.conf in a temporary folder), then `nsc farm --engine slurm --wait` of a 4-frame, 4-tile
# animation checked byte for byte against `nsc render --frames`, one task cancelled on purpose
# and recovered by --resume. Every daemon it starts is stopped by its pid on every exit path.
# Needs root or passwordless sudo (the daemons run as root); exit 77 (skipped) otherwise.
set -u
nsc=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); root=$(cd "$2" && pwd)
if [[ $(id -u) -ne 0 ]]; then
    if sudo -n true 2>/dev/null; then exec sudo -n -E bash "$0" "$@"; fi
    echo "SKIPPED: the Slurm harness needs root or passwordless sudo to run munged and slurmd"
    exit 77
fi
if ! command -v munged >/dev/null || ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null; then
    bash "$root/cmake/install-deps.sh" --test >&2 || { echo "SKIPPED: cannot install slurm-wlm and munge"; exit 77; }
fi

tmp=$(mktemp -d /tmp/nsc-slurm.XXXXXX)
pids=()
# Running and not a zombie (an exited child of this shell stays one until waited for).
alive() { local state; state=$(ps -o stat= -p "$1" 2>/dev/null) && [[ $state != Z* ]]; }
cleanup() {
    local code=$?
    trap - EXIT INT TERM
    if [[ -f "$tmp/slurm.conf" ]] && alive "${pids[1]:-0}"; then
        # Jobs ended first, so no slurmstepd (which slurmd leaves to itself) outlives the cluster.
        export SLURM_CONF=$tmp/slurm.conf
        timeout 5 scancel --user=root 2>/dev/null
        for _ in $(seq 50); do [[ -z $(timeout 2 squeue -h 2>/dev/null) ]] && break; sleep 0.1; done
    fi
    # The Slurm daemons first, munged (started first) last: they authenticate through it.
    local order=()
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do order+=("${pids[i]}"); done
    for pid in "${order[@]}"; do
        kill "$pid" 2>/dev/null
        for _ in $(seq 50); do alive "$pid" || break; sleep 0.1; done
        alive "$pid" && kill -9 "$pid" 2>/dev/null
        wait "$pid" 2>/dev/null
    done
    rm -rf "$tmp"
    exit $code
}
trap cleanup EXIT
trap 'exit 130' INT TERM
fail() { echo "FAIL: $*"; for f in "$tmp"/log/*.log; do echo "== $f"; tail -5 "$f"; done; exit 1; }

# munge, on a socket of its own.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/work"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
# In the foreground (a job of this shell), so its pid is known and it dies with no orphan.
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
    --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" \
    --seed-file="$tmp/munge/munged.seed" >"$tmp/log/munged.out" 2>&1 & pids+=($!)
for _ in $(seq 50); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || fail "munged did not start"

# Free ports for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s=[socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
node=$(hostname -s)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=nsctest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
SchedulerType=sched/backfill
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$tmp/log/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 100); do
    [[ $(sinfo -h -o %T 2>/dev/null) == idle ]] && break
    sleep 0.2
done
[[ $(sinfo -h -o %T 2>/dev/null) == idle ]] || fail "the node did not come up idle"
echo "cluster up"

# The scene: four frames, each four tiles, one task per frame (--chunk 4).
cd "$tmp/work"
cat > anim.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <4, 6, -5> color rgb 1 }
sphere { <sin(clock*2*pi), 0.8, cos(clock*2*pi)>, 0.8 pigment { color rgb <1, 0.4, 0.2> } finish { phong 0.6 } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.2 } }
POV
opts=(--frames 1:4 --width 64 --height 48 --spp 4)
"$nsc" render anim.pov -o ref.png "${opts[@]}" --quiet || fail "the local render"
"$nsc" farm anim.pov -o out.png "${opts[@]}" --tiles 4 --chunk 4 --engine slurm --wait \
    || fail "nsc farm --engine slurm --wait"
for f in 1 2 3 4; do cmp -s ref$f.png out$f.png || fail "frame $f differs from nsc render --frames"; done
echo "farm on Slurm: 4 frames byte-identical"

# A task cancelled on purpose: the array held, task 2 cancelled, the rest released.
rm -f out?.png
"$nsc" farm anim.pov -o out.png "${opts[@]}" --tiles 4 --chunk 4 --engine slurm --wait \
    --sbatch --hold >farm.out 2>&1 &
farm_pid=$!
for _ in $(seq 100); do [[ -s out.farm/submitted.json ]] && break; sleep 0.1; done
job=$(python3 -c 'import json,sys; print(json.load(open("out.farm/submitted.json"))["array_job"])')
[[ -n $job ]] || fail "no array job recorded"
scancel "${job}_2"
scontrol release "$job"
wait $farm_pid; rc=$?
[[ $rc == 1 ]] || fail "a farm with a cancelled task exited $rc: $(cat farm.out)"
grep -q "task 2: .*task-2.log" farm.out || fail "the cancelled task is not named: $(cat farm.out)"
[[ ! -e out2.png ]] || fail "a frame was merged from missing parts"
"$nsc" farm anim.pov -o out.png "${opts[@]}" --tiles 4 --chunk 4 --engine slurm --wait --resume \
    >resume.out 2>&1 || fail "--resume: $(cat resume.out)"
grep -q "(1 to run)" resume.out || fail "--resume did not submit only the missing task: $(cat resume.out)"
for f in 1 2 3 4; do cmp -s ref$f.png out$f.png || fail "frame $f after --resume differs"; done
echo "cancelled task recovered by --resume"
echo "1 passed, 0 failed"
