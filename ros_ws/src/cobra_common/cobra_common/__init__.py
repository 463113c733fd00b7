"""What every COBRA package shares (the contract, the spin loop, health, message checks, lockstep stamps, config schema)."""
