"""The frep_farm command line: `animate` and `poster`, their options, and the exit codes
(0 done; 1 failure; 2 usage mistake; 3 scheduler unreachable)."""
import argparse
import sys

from frep_farm.errors import EXIT_USAGE, FarmError


def cluster_options(p):
    g = p.add_mutually_exclusive_group()
    g.add_argument("--scheduler", metavar="ADDRESS",
                   help="a running Dask scheduler, e.g. tcp://host:8786; default: an embedded "
                        "LocalCluster")
    g.add_argument("--local", type=int, metavar="WORKERS",
                   help="LocalCluster worker processes; default: one per CPU")
    p.add_argument("--threads", type=int, default=1,
                   help="threads per LocalCluster worker (default 1)")
    p.add_argument("--frep", metavar="PATH",
                   help="the frep executable (default: $FREP_BIN, else frep on PATH); every "
                        "worker must see the same build at the same path")
    p.add_argument("--scene", metavar="FILE", help="scene file (frep --scene)")
    p.add_argument("--backend", choices=["auto", "gpu", "cpu"], help="frep --backend")
    p.add_argument("--param", metavar="a1,a2,...", help="frep --param")


def parser():
    top = argparse.ArgumentParser(prog="python3 -m frep_farm",
                                  description="frep animations and posters on a Dask cluster")
    sub = top.add_subparsers(dest="command", required=True)
    a = sub.add_parser("animate", help="the frames of frep animate as Dask tasks")
    a.add_argument("model", metavar="MODEL.hf")
    a.add_argument("--vary", required=True, metavar="k=LO:HI")
    a.add_argument("--count", required=True, type=int, metavar="N")
    a.add_argument("-o", dest="out", required=True, metavar="DIR")
    a.add_argument("--orbit", type=float, default=0, metavar="DEGREES")
    a.add_argument("--frames", metavar="I:J", help="only frames I to J-1")
    a.add_argument("--format", choices=["exr", "png"], default="exr")
    a.add_argument("--size", metavar="WxH")
    a.add_argument("--frames-per-task", type=int, metavar="K",
                   help="frames a task renders (default: a few, so every worker gets several)")
    a.add_argument("--retries", type=int, default=0,
                   help="reruns of a task whose frep failed (a lost worker's task is always "
                        "rerun by Dask)")
    cluster_options(a)
    p = sub.add_parser("poster", help="one large image as tiles (frep render --crop)")
    p.add_argument("model", metavar="MODEL.hf")
    p.add_argument("--size", required=True, metavar="WxH")
    p.add_argument("--tiles", required=True, metavar="CxR", help="columns x rows of tiles")
    p.add_argument("-o", dest="out", required=True, metavar="poster.exr|poster.png")
    p.add_argument("--keep-tiles", action="store_true", help="keep OUTPUT.tiles/ afterwards")
    cluster_options(p)
    return top


def main(argv=None):
    try:
        o = parser().parse_args(argv)
    except SystemExit as e:
        return EXIT_USAGE if e.code not in (0, None) else 0
    try:
        if o.command == "animate":
            if o.count < 1:
                raise FarmError("--count must be at least 1", EXIT_USAGE)
            from frep_farm import animate
            return animate.run(o)
        from frep_farm import poster
        return poster.run(o)
    except FarmError as e:
        print("frep_farm: error: %s" % e, file=sys.stderr)
        return getattr(e, "code", 1)
    except KeyboardInterrupt:
        print("frep_farm: interrupted", file=sys.stderr)
        return 130
