"""A ground system's side of the ARTSS CCSDS link, written here from the standards and from the
XTCE semantics, independently of the simulator's C code: an XTCE-driven packet decoder and command
builder that reads only the exported XTCE document, TM frame deframing (CCSDS 131.0-B, 132.0-B),
CLTU and TC frame encoding (231.0-B, 232.0-B) and the ground's half of COP-1 (232.1-B)."""
import struct
import xml.etree.ElementTree as ET

NS = {"x": "http://www.omg.org/spec/XTCE/20180204"}
ASM = bytes.fromhex("1ACFFC1D")


def crc16(data, crc=0xFFFF):
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def pn_sequence(taps, n):
    """Pseudo-randomiser sequence from the all-ones state: taps are the exponents below x^8 of
    the generator polynomial (131.0-B: x^8+x^7+x^5+x^3+1, 231.0-B: x^8+x^6+x^4+x^3+x^2+x+1),
    written as a Fibonacci register whose output bit is the oldest one."""
    reg = [1] * 8  # reg[0] oldest
    out = bytearray()
    for _ in range(n):
        byte = 0
        for _ in range(8):
            bit = reg[0]
            byte = (byte << 1) | bit
            # x^8 = sum of the other terms: new bit = XOR of the taps counted from the oldest
            fb = 0
            for t in taps:
                fb ^= reg[t]
            reg = reg[1:] + [fb]
        out.append(byte)
    return bytes(out)


TM_PN = pn_sequence([0, 3, 5, 7], 255)
TC_PN = pn_sequence([0, 1, 2, 3, 4, 6], 255)


def randomise(data, seq):
    return bytes(b ^ seq[i % 255] for i, b in enumerate(data))


def bch_parity(info):
    """231.0-B: g(x) = x^7 + x^6 + x^2 + 1, parity complemented, filler bit 0."""
    bits = []
    for b in info:
        bits += [(b >> (7 - i)) & 1 for i in range(8)]
    reg = 0
    for bit in bits:
        fb = ((reg >> 6) & 1) ^ bit
        reg = (reg << 1) & 0x7F
        if fb:
            reg ^= 0b1000101
    return ((~reg) & 0x7F) << 1


def cltu(data, rnd=False):
    data = bytes(data) + b"\x55" * ((-len(data)) % 7)
    if rnd:
        data = randomise(data, TC_PN)
    out = b"\xEB\x90"
    for i in range(0, len(data), 7):
        blk = data[i:i + 7]
        out += blk + bytes([bch_parity(blk)])
    return out + bytes.fromhex("C5C5C5C5C5C5C579")


def tc_frame(scid, vcid, seq, data, bypass=False, ctrl=False, seg=True):
    body = (b"" if ctrl or not seg else b"\xC0") + bytes(data)
    length = 5 + len(body) + 2
    hdr = struct.pack(">HHB", (int(bypass) << 13) | (int(ctrl) << 12) | scid,
                      (vcid << 10) | (length - 1), seq & 0xFF)
    f = hdr + body
    return f + struct.pack(">H", crc16(f))


def clcw_fields(w):
    return {"type": w >> 31, "cop": (w >> 24) & 3, "vcid": (w >> 18) & 0x3F,
            "lockout": (w >> 13) & 1, "wait": (w >> 12) & 1, "retransmit": (w >> 11) & 1,
            "farm_b": (w >> 9) & 3, "vr": w & 0xFF}


class Deframer:
    """TM frames to packets, per virtual channel, following the first header pointer."""

    def __init__(self, link):
        self.flen = link["ccsds.tm.frame_length"]
        self.scid = link["ccsds.spacecraft_id"]
        self.rnd = link["ccsds.tm.randomise"]
        self.ocf = link["ccsds.tm.ocf"]
        self.fecf = link["ccsds.tm.fecf"]
        self.buf = b""
        self.vc = {}
        self.packets = []
        self.frames = self.bad = self.idle = 0
        self.mc = None
        self.mc_gaps = 0
        self.clcw = None

    def stream(self, data):
        self.buf += data
        unit = 4 + self.flen
        while len(self.buf) >= unit:
            i = self.buf.find(ASM)
            if i < 0:
                self.buf = self.buf[-3:]
                return
            if len(self.buf) - i < unit:
                self.buf = self.buf[i:]
                return
            f = self.buf[i + 4:i + unit]
            self.buf = self.buf[i + unit:]
            self.frame(randomise(f, TM_PN) if self.rnd else f)

    def frame(self, f):
        assert len(f) == self.flen, len(f)
        if self.fecf and crc16(f[:-2]) != struct.unpack(">H", f[-2:])[0]:
            self.bad += 1
            for v in self.vc.values():
                v["sync"] = False
            return
        w0, mc, vcc, dfs = struct.unpack(">HBBH", f[:6])
        assert w0 >> 14 == 0 and (w0 >> 4) & 0x3FF == self.scid, hex(w0)
        vcid = (w0 >> 1) & 7
        assert (w0 & 1) == int(self.ocf)
        if self.mc is not None and mc != (self.mc + 1) & 0xFF:
            self.mc_gaps += (mc - self.mc - 1) & 0xFF
        self.mc = mc
        self.frames += 1
        end = self.flen - (2 if self.fecf else 0)
        if self.ocf:
            self.clcw = struct.unpack(">I", f[end - 4:end])[0]
            end -= 4
        data = f[6:end]
        fhp = dfs & 0x7FF
        if fhp == 0x7FE:
            self.idle += 1
            return
        v = self.vc.setdefault(vcid, {"sync": False, "buf": b""})
        if not v["sync"]:
            if fhp == 0x7FF:
                return
            v["buf"], v["sync"] = b"", True
            data = data[fhp:]
        v["buf"] += data
        while len(v["buf"]) >= 6:
            n = 7 + struct.unpack(">H", v["buf"][4:6])[0]
            if len(v["buf"]) < n:
                break
            pkt, v["buf"] = v["buf"][:n], v["buf"][n:]
            if struct.unpack(">H", pkt[:2])[0] & 0x7FF != 0x7FF:
                self.packets.append((vcid, pkt))


def bits_at(pkt, offset, size):
    need = (offset + size + 7) // 8
    v = int.from_bytes(pkt[offset // 8:need], "big")
    total = (need - offset // 8) * 8
    return (v >> (total - (offset % 8) - size)) & ((1 << size) - 1)


class Xtce:
    """What XTCE says about decoding and commanding, from the document alone."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.link = {}
        for a in root.findall("x:AncillaryDataSet/x:AncillaryData", NS):
            t = a.text.strip()
            try:
                self.link[a.get("name")] = int(t, 0) if not t.startswith("1ACF") else t
            except ValueError:
                self.link[a.get("name")] = t
        self.types = {}
        for t in root.find("x:TelemetryMetaData/x:ParameterTypeSet", NS):
            self.types[t.get("name")] = t
        self.params = {p.get("name"): p.get("parameterTypeRef")
                       for p in root.findall("x:TelemetryMetaData/x:ParameterSet/x:Parameter", NS)}
        self.containers = {}
        for c in root.findall("x:TelemetryMetaData/x:ContainerSet/x:SequenceContainer", NS):
            entries = []
            for e in c.findall("x:EntryList/x:ParameterRefEntry", NS):
                loc = int(e.find("x:LocationInContainerInBits/x:FixedValue", NS).text)
                cond = e.find("x:IncludeCondition/x:Comparison", NS)
                entries.append((e.get("parameterRef"), loc,
                                None if cond is None else (cond.get("parameterRef"),
                                                           cond.get("value"),
                                                           cond.get("comparisonOperator", "=="))))
            base = c.find("x:BaseContainer", NS)
            restr = []
            if base is not None:
                for cmp in base.findall("x:RestrictionCriteria//x:Comparison", NS):
                    restr.append((cmp.get("parameterRef"), cmp.get("value")))
            self.containers[c.get("name")] = {
                "abstract": c.get("abstract") == "true", "entries": entries,
                "base": None if base is None else base.get("containerRef"), "restr": restr}
        self.commands = {m.get("name"): m
                         for m in root.findall("x:CommandMetaData/x:MetaCommandSet/x:MetaCommand",
                                               NS)}
        self.arg_types = {t.get("name"): t
                          for t in root.find("x:CommandMetaData/x:ArgumentTypeSet", NS)}

    def _size(self, t):
        enc = t.find("x:IntegerDataEncoding", NS)
        if enc is None:
            enc = t.find("x:FloatDataEncoding", NS)
        if enc is None:
            enc = t.find("x:Encoding/x:IntegerDataEncoding", NS)
        return enc

    def raw(self, name, pkt, loc):
        t = self.types[self.params[name]]
        enc = self._size(t)
        size = int(enc.get("sizeInBits"))
        r = bits_at(pkt, loc, size)
        if enc.tag.endswith("FloatDataEncoding"):
            return struct.unpack(">f", r.to_bytes(4, "big"))[0], t, enc
        if enc.get("encoding") == "twosComplement" and r >> (size - 1):
            r -= 1 << size
        return r, t, enc

    def eng(self, name, pkt, loc):
        r, t, enc = self.raw(name, pkt, loc)
        tag = t.tag.split("}")[1]
        if tag == "EnumeratedParameterType":
            labels = {int(e.get("value")): e.get("label")
                      for e in t.findall("x:EnumerationList/x:Enumeration", NS)}
            return labels.get(r, r), r
        if tag == "AbsoluteTimeParameterType":
            e = t.find("x:Encoding", NS)
            return r * float(e.get("scale")) + float(e.get("offset")), r
        poly = enc.find("x:DefaultCalibrator/x:PolynomialCalibrator", NS)
        if poly is not None:
            return sum(float(tm.get("coefficient")) * r ** int(tm.get("exponent"))
                       for tm in poly.findall("x:Term", NS)), r
        spl = enc.find("x:DefaultCalibrator/x:SplineCalibrator", NS)
        if spl is not None:
            pts = [(float(p.get("raw")), float(p.get("calibrated")))
                   for p in spl.findall("x:SplinePoint", NS)]
            if r <= pts[0][0]:
                return pts[0][1], r
            for (r0, e0), (r1, e1) in zip(pts, pts[1:]):
                if r <= r1:
                    return e0 + (e1 - e0) * (r - r0) / (r1 - r0), r
            return pts[-1][1], r
        return float(r), r

    def quantum(self, name):
        """Half the engineering step of one raw count (the ground cannot know better)."""
        t = self.types[self.params[name]]
        enc = self._size(t)
        poly = enc.find("x:DefaultCalibrator/x:PolynomialCalibrator", NS)
        if enc.tag.endswith("FloatDataEncoding"):
            return None
        if poly is not None:
            terms = {int(tm.get("exponent")): float(tm.get("coefficient"))
                     for tm in poly.findall("x:Term", NS)}
            if set(terms) <= {0, 1}:
                return abs(terms.get(1, 0.0)) / 2
        spl = enc.find("x:DefaultCalibrator/x:SplineCalibrator", NS)
        if spl is not None:
            pts = [(float(p.get("raw")), float(p.get("calibrated")))
                   for p in spl.findall("x:SplinePoint", NS)]
            return max(abs((e1 - e0) / (r1 - r0)) for (r0, e0), (r1, e1) in zip(pts, pts[1:])) / 2
        return 0.5

    def string(self, t, pkt, loc, values):
        """A variable-length string whose size in bits is another parameter's raw value times
        the LinearAdjustment's slope (XTCE 1.2 StringDataEncoding/Variable/DynamicValue)."""
        dyn = t.find("x:StringDataEncoding/x:Variable/x:DynamicValue", NS)
        ref = dyn.find("x:ParameterInstanceRef", NS).get("parameterRef")
        adj = dyn.find("x:LinearAdjustment", NS)
        bits = values[ref][1] * int(adj.get("slope", "1")) + int(adj.get("intercept", "0"))
        text = pkt[loc // 8:(loc + bits) // 8].decode(
            t.find("x:StringDataEncoding", NS).get("encoding", "UTF-8"))
        return text, text

    def _chain(self, name):
        out = []
        while name is not None:
            out.append(name)
            name = self.containers[name]["base"]
        return out

    def decode(self, pkt):
        """Every parameter of every container whose restrictions hold: {name: (eng, raw)}."""
        values = {}
        for cname, c in self.containers.items():
            if c["abstract"]:
                continue
            chain = self._chain(cname)
            entries = [e for n in reversed(chain) for e in self.containers[n]["entries"]]
            where = {e[0]: e[1] for e in entries}
            ok = True
            for n in chain:
                for pref, val in self.containers[n]["restr"]:
                    if pref not in where:
                        parent = [e for m in self._chain(self.containers[n]["base"])
                                  for e in self.containers[m]["entries"] if e[0] == pref]
                        where[pref] = parent[0][1]
                    if str(self.raw(pref, pkt, where[pref])[0]) != val:
                        ok = False
            if not ok:
                continue
            for pname, loc, cond in entries:
                if cond is not None:
                    v = self.raw(cond[0], pkt, where[cond[0]])[0]
                    if not {">=": v >= int(cond[1]), "==": v == int(cond[1]),
                            "<": v < int(cond[1])}[cond[2]]:
                        continue
                t = self.types[self.params[pname]]
                if t.tag.endswith("StringParameterType"):
                    values[pname] = self.string(t, pkt, loc, values)
                    continue
                if loc + int(self._size(self.types[self.params[pname]]).get("sizeInBits")) \
                        <= len(pkt) * 8:
                    values[pname] = self.eng(pname, pkt, loc)
        return values

    def command(self, mnemonic, value=None, seq=0):
        """The packet of a MetaCommand with the packet error control appended (packet.crc)."""
        m = self.commands[mnemonic]
        bits, n = 0, 0
        for e in m.find("x:CommandContainer/x:EntryList", NS):
            tag = e.tag.split("}")[1]
            if tag == "FixedValueEntry":
                size = int(e.get("sizeInBits"))
                v = int(e.get("binaryValue"), 16)
                if e.get("name") == "CCSDS_SEQ":
                    v = (v & 0xC000) | (seq & 0x3FFF)
            else:
                arg = m.find("x:ArgumentList/x:Argument", NS)
                t = self.arg_types[arg.get("argumentTypeRef")]
                size = int(t.find("x:IntegerDataEncoding", NS).get("sizeInBits"))
                labels = {e2.get("label"): int(e2.get("value"))
                          for e2 in t.findall("x:EnumerationList/x:Enumeration", NS)}
                if value in labels:
                    v = labels[value]
                else:
                    terms = {int(tm.get("exponent")): float(tm.get("coefficient"))
                             for tm in t.findall(".//x:Term", NS)}
                    v = round((float(value) - terms.get(0, 0.0)) / terms.get(1, 1.0))
            bits = (bits << size) | v
            n += size
        pkt = bits.to_bytes(n // 8, "big")
        return pkt + struct.pack(">H", crc16(pkt))


class Fop:
    """The ground's half of COP-1, just enough for the tests: Type-AD frames numbered V(S), kept
    until the CLCW's report value acknowledges them, resent on the retransmit flag."""

    def __init__(self, link, send):
        self.scid = link["ccsds.spacecraft_id"]
        self.vcid = link["ccsds.tc.vc"]
        self.seg = bool(link["ccsds.tc.segment_header"])
        self.rnd = bool(link["ccsds.tc.randomise"])
        self.send = send
        self.vs = 0
        self.sent = {}

    def ad(self, packet):
        f = tc_frame(self.scid, self.vcid, self.vs, packet, seg=self.seg)
        self.sent[self.vs] = f
        self.vs = (self.vs + 1) & 0xFF
        self.send(cltu(f, self.rnd))
        return f

    def bd(self, packet):
        self.send(cltu(tc_frame(self.scid, self.vcid, 0, packet, bypass=True, seg=self.seg),
                       self.rnd))

    def unlock(self):
        self.send(cltu(tc_frame(self.scid, self.vcid, 0, b"\x00", bypass=True, ctrl=True),
                       self.rnd))

    def clcw(self, w):
        """Acknowledges what the report value covers; resends the rest when asked to."""
        c = clcw_fields(w)
        for ns in list(self.sent):
            if ((c["vr"] - ns - 1) & 0xFF) < 128:
                del self.sent[ns]
        if c["retransmit"] and not c["lockout"]:
            self.resend(c["vr"])
        return c

    def resend(self, vr):
        """What FOP-1's timer does: every unacknowledged frame again, in order from V(R)."""
        for ns in sorted(self.sent, key=lambda k: (k - vr) & 0xFF):
            self.send(cltu(self.sent[ns], self.rnd))
