"""What the reader sees: the replication status (claims and gate) and the claims block each scene's
summary writes; the book's substitutions.
"""
