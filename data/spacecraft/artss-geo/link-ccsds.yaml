# A standard space link for artss-geo (docs/link.md, docs/ground-systems.md): TM transfer frames
# (CCSDS 132.0-B) behind the attached sync marker, telecommands as CLTUs (231.0-B) holding TC
# transfer frames (232.0-B) under COP-1 (232.1-B). Selected by a scenario's `link: ccsds`.
profile: ccsds
pus: true                    # PUS services 1, 3, 5, 9, 17 (ECSS-E-ST-70-41C), docs/link.md
spacecraft_id: 0x2A          # 10 bits, the same on TM and TC (0..1023)
tm:
  frame_length: 1115         # octets, primary header to FECF (32..2048)
  ocf: true                  # operational control field carrying the CLCW
  fecf: true                 # frame error control field, CRC-16-CCITT
  randomise: false           # 131.0-B pseudo-randomiser on the TCP stream (never the ASM)
  vc_hk: 0                   # minor frame packets
  vc_dwell: 1                # dwell packets
  vc_pus: 2                  # PUS reports (their own channel: a ground system can give it a PUS
                             # packet preprocessor; the same VC as another is allowed)
  vc_idle: 7                 # idle frames ...
  idle_frame_ms: 1000        # ... when no other frame went out for this long (250 ms steps)
tc:
  vc: 0                      # the virtual channel FARM-1 serves
  segment_header: true       # 232.0-B segment header (unsegmented, MAP 0)
  fecf: true
  randomise: false           # 231.0-B randomiser of the CLTU information
  frame_max: 1024            # longest TC frame accepted, octets
  window: 10                 # FARM-1 sliding window width W (even, 2..254)
