# trace-read.yaml - bench/run.sh step 5: a traced run that writes many job events
# fast: 20 load tasks of 2 us every 500 us (40 000 jobs/s; utilization by wcet 0.8,
# by the 2 us actually spent 0.08), rate
# monotonic; bench/run.sh sets --duration so the trace holds 10^6 jobs (25 s; 10^5
# and 2.5 s with --quick), then reads it with `rtframe export` and with
# `babeltrace2 -c sink.utils.dummy`.
#
#   rtframe run bench/configs/trace-read.yaml --duration 2.5s
name: trace-read
duration: 25s
scheduler: rm
tasks:
  - {name: r00, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r01, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r02, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r03, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r04, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r05, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r06, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r07, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r08, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r09, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r10, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r11, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r12, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r13, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r14, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r15, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r16, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r17, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r18, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
  - {name: r19, kind: load, period: 500us, wcet: 20us, load: {exec: 2us}}
