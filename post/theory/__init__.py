"""Theory references for the FloeSPH floe cases (post/theory/README.md).

    linear_floe         small-floe limits of linear wave theory, Stokes drift (Z19 (31))
    beam_on_foundation  finite free-free beam on a Winkler foundation (Hetenyi 1946)
    floating_plate      finite floating elastic plate in finite depth (Meylan & Squire 1994,
                        Kohout & Meylan 2008 eigenfunction matching)

Import with post/ on sys.path: `from theory import floating_plate`. Each module also runs as a
command-line tool (`/usr/bin/python3 post/theory/floating_plate.py --help`).
"""
