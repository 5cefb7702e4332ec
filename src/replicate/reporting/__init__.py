"""What the reader sees: the replication status, the book's substitutions and the query language
both read results with.
"""
