"""Shared by the bench report scripts (bench/*/report.py, interleaved.py): the CPU's name
and the hand-written notes that a regenerated results file keeps after its marker line."""
import os


def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "?"


def kept_notes(path, mark):
    """What follows mark in the file at path ('' if either is missing)."""
    if not os.path.exists(path):
        return ""
    text = open(path).read()
    return text.split(mark, 1)[1] if mark in text else ""
