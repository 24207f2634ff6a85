"""Speech: recognition (PocketSphinx) and synthesis (espeak-ng, festival) behind small protocols.

Recognition turns audio into words added and revoked as hypotheses change and, at the end of an
utterance, an n-best list with probabilities; synthesis turns replies into audio. The package
knows nothing of dialogue rules or pixels: the agent side wires it in (``docs/speech.md``).
"""
