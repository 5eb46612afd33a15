# bench/: benchmark programs that print tables (never timed assertions).
