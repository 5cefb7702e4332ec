"""replicate: a one-command replication of Singh & Hanna, "Pick-up and impact of flexible bodies"."""
