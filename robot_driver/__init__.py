"""The high-voltage side: the safety gate, device backends and emulators, and the gas sensor."""
