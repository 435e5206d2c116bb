#pragma once
/// `crumple plot OUTDIR`: PNG plots of a run's histories (energy balance, rigid-wall and contact
/// forces, contact energies, history nodes), written beside them by Python's matplotlib.
#include <string>

namespace crumple::app {

/// Plots the histories in `outdir` under `title` (empty: the folder's name); returns the exit
/// code. A folder without glstat.csv is bad input (InputError); Python or matplotlib missing or
/// failing is a RunError naming what to install.
int plot_histories(const std::string& outdir, const std::string& title);

} // namespace crumple::app
