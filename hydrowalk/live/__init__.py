"""``hydrowalk live``: drive a running diagram from the browser (Meshcat controls, follow camera, log)."""
