# bench/: benchmark programs (never run by `meson test`); bench/run.sh drives them.
