"""A figure of ``railvib plot`` drawn by matplotlib from its data (``Model.plot`` without
``out``): the same panels, curves, labels, log axes, reference lines and bands."""


#: How each of the figures' styles is drawn by matplotlib.
_STYLES = {
    "line": {"linestyle": "-"},
    "dashed": {"linestyle": "--"},
    "markers": {"linestyle": "none", "marker": "o", "markersize": 3},
    "line-markers": {"linestyle": "-", "marker": "o", "markersize": 3},
}


def matplotlib_figure(figure_class, title: str, panels) -> "object":
    """A matplotlib Figure of the panels side by side (at most three a row), as ``railvib
    plot`` lays them out."""
    per_row = 3
    rows = (len(panels) + per_row - 1) // per_row
    cols = min(len(panels), per_row)
    fig = figure_class(figsize=(6.3, 2.6 * rows + 0.6), layout="constrained")
    fig.suptitle(title, fontsize=9)
    axes = fig.subplots(rows, cols, squeeze=False)
    for k, (ptitle, xlabel, ylabel, log_y, y_range, marks, bands, series) in enumerate(panels):
        ax = axes[k // per_row][k % per_row]
        for lo, hi, label, colour in bands:
            ax.axhspan(lo, hi, color=colour, zorder=0, label=None)
            ax.text(1.0, (lo + hi) / 2, f" {label}", transform=ax.get_yaxis_transform(),
                    fontsize=6, va="center", clip_on=True)
        for label, x, y, colour, style in series:
            ax.plot(x, y, color=colour, label=label or None, **_STYLES[style])
        for x, label in marks:
            ax.axvline(x, color="0.5", linewidth=0.8, linestyle=":")
        if log_y:
            ax.set_yscale("log")
        if y_range is not None:
            ax.set_ylim(*y_range)
        ax.set_title(ptitle, fontsize=8)
        ax.set_xlabel(xlabel, fontsize=7)
        ax.set_ylabel(ylabel, fontsize=7)
        ax.tick_params(labelsize=6)
        if any(label for label, *_ in series):
            ax.legend(fontsize=6)
    for k in range(len(panels), rows * cols):
        axes[k // per_row][k % per_row].set_visible(False)
    return fig
