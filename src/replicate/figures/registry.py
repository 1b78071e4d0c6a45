"""The registry of figure targets: one line per figure module, in the order of the plan and of all_figures.

A file of its own (issue 52, item 3) so that registering a figure reruns no other figure's measurement: a measure
job's inputs are the code it runs for its own figure (``replicate.workflow_plan.WorkflowPlan.sources`` leaves
this list out of them), and the line a new figure adds changes nothing another figure computes.  Everything
else reads it through :data:`replicate.figures.REGISTRY`."""
from importlib import import_module

PACKAGE = "replicate.figures"

#: target name -> figure module, one line each (the order is the order of the plan and of all_figures)
MODULES = {
    "fig2d": import_module(".fig2d", PACKAGE),
    "fig3b": import_module(".fig3b", PACKAGE),
    "fig3cd": import_module(".fig3cd", PACKAGE),
    "fig4d": import_module(".fig4d", PACKAGE),
    "fig4e": import_module(".fig4e", PACKAGE),
    "fig5": import_module(".fig5", PACKAGE),
    "fig6b": import_module(".fig6b", PACKAGE),
    "fig7": import_module(".fig7", PACKAGE),
    "fig8": import_module(".fig8", PACKAGE),
    "fig9": import_module(".fig9", PACKAGE),
    "polygon": import_module(".polygon", PACKAGE),
    "corner_angle": import_module(".corner_angle", PACKAGE),
    "corner_escapes": import_module(".corner_escapes", PACKAGE),
    "movies": import_module(".movies", PACKAGE),
}
