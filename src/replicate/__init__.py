"""replicate: the self-propelled-rod (SPR) model of Kapadia & Kudrolli, re-built figure by figure."""
__version__ = "0.1.0"
