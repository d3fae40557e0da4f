# The SSVEP window-length trade-off behind Table 1 of Ha 2021: the offline evaluation of
# ha2021_offline.yaml with EMSI epochs of 2, 3, 4, 5 and 6 s, each from the gaze onset, on Oz and
# on O1/Oz/O2 (ten conditions, named <channels>ch_<epoch>s in metrics.json's ssvep.conditions;
# 1ch_3s, 3ch_3s, 1ch_4s and 3ch_4s carry the paper's figures). A longer epoch gives EMSI more
# cycles to lock on (accuracy up) but takes longer per selection (Wolpaw ITR with T = the epoch):
#   bcisim evaluate scenarios/ha2021_ssvep_window_sweep.yaml --out DIR
#   /usr/bin/python3 scripts/plot.py ha2021-offline DIR --ssvep-condition 3ch_4s --out DIR/fig6.png
# One evaluate run, not `bcisim sweep`: the epoch lengths are one list key that the experiment
# already evaluates value by value on the same recordings. (No sweep.grid either: `bcisim sweep`
# cannot tabulate ha2021/offline's metrics yet - engine/run/metric_catalog.cpp has no entry for
# it, so `--metrics ssvep` is refused; for the spread over seeds run this file with --set seed=N.)
#
# protocol.gaze is 6 s here (5 s in the paper, Section 2.1.2): an epoch may not be longer than the
# gaze it is cut from (offline.ssvep_epochs <= protocol.gaze), so the 6 s epoch needs a 6 s gaze.
# That lengthens each of the 30 cycles (6 trials x 5 LEDs) by 1 s, the session by 30 s, and it
# changes the simulated sessions themselves (everything after the first gaze moves by 1 s, so the
# draws differ from ha2021_offline.yaml's): the 3 and 4 s conditions, EB and EMG are therefore
# close to, not equal to, ha2021_offline.yaml's (with --set protocol.gaze=5 and epochs 2-5 they
# are equal), and the false positives are per minute of the longer session.
extends: ha2021_offline.yaml
name: ha2021_ssvep_window_sweep
description: >-
  Ha 2021 offline evaluation with SSVEP (EMSI) epochs of 2 to 6 s on Oz and O1/Oz/O2: accuracy
  and ITR against the window length (6 s gaze instead of 5 s, so the session is 30 s longer).

protocol:
  gaze: 6                     # s; 5 in the paper: the 6 s epoch must fit in the gaze

offline:
  ssvep_epochs: [2, 3, 4, 5, 6]
