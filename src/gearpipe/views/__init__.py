"""Figures beyond the paper (modes, Campbell diagram, orbits, Poincare sections, bifurcations,
up/down sweeps, run-up), one module per figure, named by what they show. They are drawn into
``results/figures/<name>.{png,pdf}``; the paper's own figures are in :mod:`gearpipe.figures`."""
