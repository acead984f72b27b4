"""repro: recomputing Takuma 2020 and Ozawa et al. 2014 from first principles."""

__version__ = "0.1.0"
