"""The section-VI scenes on the discrete chain: the bubble, lowering and vibrated touchdowns, the
folded chain as a discrete chain, the peer engine, and the contact-point readings they share.
"""
