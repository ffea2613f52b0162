# slung_primitives: small reusable blocks (sources, gains, holds, sinks).
