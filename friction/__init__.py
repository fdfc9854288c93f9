"""Ice friction: the F.A.S.T. models of Poirier (2011) and the ice physics they use.

No MuJoCo here: plain numpy/numba on SI floats.
"""
