"""Writers of domains: YAML and OpenDial XML output, and comparison of two domains."""
