"""The command line of scripts/plot."""

DOC = """Plots of a studyrun results database.

    scripts/plot KIND DB [--case N ...] [--speed RPM] [--x COLUMN --y COLUMN] [--where SQL] [--value COLUMN]
                [--output FILE | --format png|svg|pdf]

KIND
  friction-curve  required friction mu*(Omega) of one or more cases against the
                  backward precession frequency, the specified mu, the whirl
                  bands shaded and the whip frequency marked (the paper's Figs.
                  4, 5, 8, 10). Needs analyses.analytic.curve_points > 0.
  map             --x speed_rpm --y PARAMETER: the observed regime of every
                  transient run as a cell centred on its speed (cells only
                  where runs are), with every analytic whirl band and the whip
                  onset overlaid; --speed-axis linear|log|category (auto: log
                  where the speeds span a decade). With --x and --y two swept
                  model parameters of an analytic study: a map of --value
                  (whip_hz, onset_rpm, friction_threshold: the first band's,
                  any_band_friction_threshold or whip_mode_k), --scale
                  linear|log|clip. Where other parameters vary too, pick them
                  with --where "contact_friction = 0.2" (recorded in the
                  title), or ask for the mean with --average (the title says
                  over what); neither map averages or overdraws unasked.
  orbit           --case N --speed RPM: rotor and stator orbits at the contact,
                  and their relative motion inside the clearance circle.
                  Needs analyses.transient.store_series > 0.
  cascade         --case N [--speed RPM]: full-spectrum (forward and backward)
                  cascade of a run whose speed varies (a run-down), with the
                  time-resolved precession and the analytic whip frequency.
                  Needs analyses.transient.store_series > 0.
  campbell        --case N: whirl frequencies of the modal analysis against
                  running speed, forward and backward branches, the 1x line,
                  and the critical speeds where a forward branch crosses it
                  (marked, listed and printed; backward crossings apart: an
                  unbalance does not excite them on isotropic supports),
                  points coloured by log decrement; --max-speed RPM,
                  --max-frequency HZ limit the axes. Needs analyses.modal.
  bode            --case N: the unbalance response of every probe (0-peak
                  amplitude, log scale, and phase) against running speed, the
                  critical speeds marked. Needs analyses.unbalance.
  polar           --case N: the same response as a phasor path per probe.
  mode-shape      --case N [--speed RPM]: the normalised x deflection of every
                  stored mode along the rotor, with its frequency and log
                  decrement. Needs analyses.modal.shapes: true.
  sensitivity     [--value OUTPUT]: the first-order and total Sobol indices of
                  one output (default: the first in the table) as bars with
                  their 95 % intervals. Needs `studyrun sensitivity` first.

Every plot has units on its axes and a title naming the study and the case;
--output takes a .png, .svg or .pdf path (default, in the current folder:
<study>-case<N>-<kind>.<format>, with the run's speed for an orbit or cascade:
<study>-case2-400rpm-orbit.png). Exit 0 with the file written; 2 with a
one-line message when the database lacks what the plot needs.

Examples
  scripts/plot friction-curve simple-shaft.db --case 1 --case 2
  scripts/plot map transient.db --x speed_rpm --y rotor_contact_location --output map.svg
  scripts/plot orbit transient.db --case 1 --speed 360
  scripts/plot cascade rundown.db --case 1
  scripts/plot campbell two-disk-rotor.db --case 1
  scripts/plot sensitivity whip-onset.db --value whip.onset_rpm
  scripts/plot bode two-disk-unbalance.db --case 1
  scripts/plot mode-shape two-disk-unbalance.db --case 1 --speed 3000
"""
import argparse
import sqlite3
import sys

from . import campbell, cascade, friction_curve, orbit, regime_map, rotordynamics, sensitivity
from .common import MissingData, connect

KINDS = {"friction-curve": friction_curve.plot, "map": regime_map.plot, "orbit": orbit.plot, "cascade": cascade.plot,
         "campbell": campbell.plot, "sensitivity": sensitivity.plot,
         "bode": rotordynamics.bode, "polar": rotordynamics.polar, "mode-shape": rotordynamics.mode_shape}


def main(argv):
    parser = argparse.ArgumentParser(prog="scripts/plot", description=DOC.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=DOC.split("\n\n", 1)[1])
    parser.add_argument("kind", choices=list(KINDS))
    parser.add_argument("db")
    parser.add_argument("--case", type=int, action="append", help="case id (repeatable for friction-curve)")
    parser.add_argument("--speed", type=float, help="running speed of the transient run [rpm]")
    parser.add_argument("--x", help="column for the x axis (map)")
    parser.add_argument("--y", help="column for the y axis (map)")
    parser.add_argument("--where", help="map: an SQL condition on the cases columns, e.g. \"contact_friction = 0.2\"")
    parser.add_argument("--value", help="map of an analytic study: whip_hz (default), onset_rpm, friction_threshold (the first band's), any_band_friction_threshold or whip_mode_k; "
                        "sensitivity: the output (whip.onset_rpm)")
    parser.add_argument("--output", help="output .png, .svg or .pdf")
    parser.add_argument("--format", choices=["png", "svg", "pdf"],
                        help="file format of the default output name (with --output: its extension must agree)")
    parser.add_argument("--scale", choices=["linear", "log", "clip"], default="linear",
                        help="map of an analytic study: colour scale; clip: the 5th-95th percentiles (outliers saturate)")
    parser.add_argument("--average", action="store_true",
                        help="map of an analytic study: average over the other swept parameters (refused without it)")
    parser.add_argument("--speed-axis", choices=["auto", "linear", "log", "category"], default="auto",
                        help="regime map: the speed axis; auto = log where the speeds span a decade or more")
    parser.add_argument("--max-speed", type=float, help="campbell: upper limit of the speed axis [rpm]")
    parser.add_argument("--max-frequency", type=float, help="campbell: upper limit of the frequency axis [Hz]")
    args = parser.parse_args(argv)
    try:
        con = connect(args.db)
        KINDS[args.kind](con, args)
    except MissingData as e:
        print(f"scripts/plot {args.kind}: {e}", file=sys.stderr)
        return 2
    except sqlite3.OperationalError as e:
        print(f"scripts/plot {args.kind}: the database lacks what the plot needs ({e})", file=sys.stderr)
        return 2
    return 0


