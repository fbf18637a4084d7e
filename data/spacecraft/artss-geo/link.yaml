# The TTC link of artss-geo (docs/link.md). Profile `packet` is the paper's link: CCSDS space
# packets back to back, one minor frame each, telecommand packets in. A scenario that says
# `link: ccsds` uses link-ccsds.yaml beside this file instead.
profile: packet
