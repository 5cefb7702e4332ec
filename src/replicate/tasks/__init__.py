"""The workflow's tasks: one function per rule, reading the config a rule passes and writing the
files it names.
"""
