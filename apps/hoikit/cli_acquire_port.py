#!/usr/bin/python3
"""A pseudo-terminal that is not a hoikit box, for the acquire CLI tests.

Usage: cli_acquire_port.py LINK MODE, MODE `echo` (answers every line with itself, as
a loop-back adapter does) or `silent` (reads and never answers). Creates the terminal,
points the symbolic link LINK at it, and runs until killed.
"""
import os
import pty
import sys
import tty

link, mode = sys.argv[1], sys.argv[2]
controller, device = pty.openpty()
tty.setraw(device)
try:
    os.unlink(link)
except FileNotFoundError:
    pass
os.symlink(os.ttyname(device), link)
while True:
    data = os.read(controller, 4096)
    if mode == "echo":
        os.write(controller, data)
