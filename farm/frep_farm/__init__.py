"""frep_farm: frep animations and posters rendered across the workers of a Dask cluster.

`python3 -m frep_farm animate ...` splits the frames of `frep animate` into tasks of a few
frames (`frep animate --frames I:J` each); `python3 -m frep_farm poster ...` renders the tiles of
one large image with `frep render --crop` and stitches them with OpenImageIO. docs/farm.md.
"""

__version__ = "1.0"
