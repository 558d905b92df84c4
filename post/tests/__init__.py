"""Unit tests of the Python post-processing and theory references.

Run from the repository root:  /usr/bin/python3 -m unittest discover -s post/tests -t post
(registered with CTest as post_python_tests)."""
