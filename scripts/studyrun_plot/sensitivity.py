"""sensitivity: first-order and total Sobol indices of one output (studyrun sensitivity), as bars."""
from .common import MissingData, output_path, pyplot, save, study_name


def plot(con, args):
    outputs = [r[0] for r in con.execute("SELECT DISTINCT output FROM sensitivity ORDER BY output")]
    if not outputs:
        raise MissingData("no sensitivity indices: run `studyrun sensitivity DB --output COLUMN` first")
    output = args.value or outputs[0]
    if output not in outputs:
        raise MissingData(f"no indices of {output}; the database has {', '.join(outputs)} (--value OUTPUT)")
    rows = con.execute("SELECT parameter, first_order, first_low, first_high, total, total_low, total_high, rows "
                       "FROM sensitivity WHERE output = ? ORDER BY total DESC", (output,)).fetchall()
    names = [r[0].replace("model.", "") for r in rows]
    plt = pyplot()
    y = range(len(rows))
    fig, ax = plt.subplots(figsize=(7.5, 0.5 * len(rows) + 1.6))
    h = 0.38
    for offset, (value, low, high, label, colour) in enumerate(
            [(1, 2, 3, "first order $S_i$", "tab:blue"), (4, 5, 6, "total $S_{Ti}$", "tab:orange")]):
        xs = [r[value] for r in rows]
        err = [[max(0, r[value] - r[low]) for r in rows], [max(0, r[high] - r[value]) for r in rows]]
        ax.barh([i + (offset - 0.5) * h for i in y], xs, height=h, xerr=err, capsize=3, color=colour, label=label)
    ax.set_yticks(list(y))
    ax.set_yticklabels(names)
    ax.invert_yaxis()
    ax.set_xlabel("Sobol index [-] (95 % bootstrap intervals)")
    ax.set_title(f"{study_name(con)}: what drives {output} ({rows[0][7]} base rows)")
    ax.axvline(0, color="black", lw=0.8)
    ax.grid(axis="x", alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    save(fig, output_path(con, args, "sensitivity", []))
