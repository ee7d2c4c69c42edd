#!/usr/bin/env python3
"""Draw the robot's wiring (docs/img/wiring.svg) from the firmware's pin table.

Python 3 standard library only:  python3 scripts/draw_wiring.py [--out docs/img/wiring.svg]

The signals and pins are those of firmware/pins.h and docs/real_robot.md ("Wiring"); the pin
numbers are those of the 40-pin DIP ATmega16/32 and the 16-pin DIP L293D. Wires between the
MCU and the L293D are drawn as net labels (each end names the other); every other part is wired.
"""
import argparse
from pathlib import Path

# ATmega16/32, DIP-40: pin number -> name.
MCU_PINS = {}
for i in range(8):
    MCU_PINS[1 + i] = f"PB{i}"        # pins 1..8
    MCU_PINS[40 - i] = f"PA{i}"       # pins 40..33
    MCU_PINS[22 + i] = f"PC{i}"       # pins 22..29
    MCU_PINS[14 + i] = f"PD{i}"       # pins 14..21
MCU_PINS.update({9: "RESET", 10: "VCC", 11: "GND", 12: "XTAL2", 13: "XTAL1",
                 30: "AVCC", 31: "GND", 32: "AREF"})

# L293D, DIP-16.
L293_PINS = {1: "EN1", 2: "IN1", 3: "OUT1", 4: "GND", 5: "GND", 6: "OUT2", 7: "IN2", 8: "VS",
             9: "EN2", 10: "IN3", 11: "OUT3", 12: "GND", 13: "GND", 14: "OUT4", 15: "IN4", 16: "VSS"}

# What each used MCU pin connects to (firmware/pins.h).
MCU_NETS = {
    1: "L293D IN1 (2)", 2: "L293D IN2 (7)", 3: "L293D IN3 (10)", 4: "L293D IN4 (15)",
    18: "L293D EN2 (9) · OC1B PWM", 19: "L293D EN1 (1) · OC1A PWM",
    10: "+5V", 11: "GND", 30: "+5V", 31: "GND", 32: "+5V",
}
L293_NETS = {1: "PD5 (19)", 2: "PB0 (1)", 7: "PB1 (2)", 9: "PD4 (18)", 10: "PB2 (3)",
             15: "PB3 (4)", 4: "GND", 5: "GND", 12: "GND", 13: "GND",
             8: "motor supply", 16: "+5V"}
USED = set(MCU_NETS) | {12, 13, 14, 15, 20, 21, 36, 37, 38, 39, 40}

PITCH = 36
TOP = 140
INK = "#222"
WIRE = "#1f5fa8"
DIM = "#999"


class Svg:
    def __init__(self, w, h):
        self.w, self.h, self.parts = w, h, []

    def add(self, s):
        self.parts.append(s)

    def line(self, *pts, colour=WIRE, width=1.6):
        p = " ".join(f"{x},{y}" for x, y in pts)
        self.add(f'<polyline points="{p}" fill="none" stroke="{colour}" stroke-width="{width}"/>')

    def rect(self, x, y, w, h, fill="#fff", stroke=INK, width=1.6, rx=0):
        self.add(f'<rect x="{x}" y="{y}" width="{w}" height="{h}" rx="{rx}" fill="{fill}" '
                 f'stroke="{stroke}" stroke-width="{width}"/>')

    def circle(self, x, y, r, fill="#fff", stroke=INK):
        self.add(f'<circle cx="{x}" cy="{y}" r="{r}" fill="{fill}" stroke="{stroke}" stroke-width="1.6"/>')

    def dot(self, x, y):
        self.circle(x, y, 3, fill=WIRE, stroke=WIRE)

    def text(self, x, y, s, size=12, anchor="start", colour=INK, weight="normal"):
        s = s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
        self.add(f'<text x="{x}" y="{y}" font-size="{size}" text-anchor="{anchor}" fill="{colour}" '
                 f'font-weight="{weight}" font-family="DejaVu Sans, Arial, sans-serif">{s}</text>')

    def poly(self, pts, fill=INK):
        p = " ".join(f"{x},{y}" for x, y in pts)
        self.add(f'<polygon points="{p}" fill="{fill}" stroke="{INK}" stroke-width="1.2"/>')

    def save(self, path):
        body = "\n".join(self.parts)
        path.write_text(f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.w}" height="{self.h}" '
                        f'viewBox="0 0 {self.w} {self.h}">\n'
                        f'<rect width="{self.w}" height="{self.h}" fill="#fff"/>\n{body}\n</svg>\n')


def gnd(svg, x, y):
    """Ground symbol hanging from (x, y)."""
    svg.line((x, y), (x, y + 10), colour=INK)
    for i, half in enumerate((9, 6, 3)):
        svg.line((x - half, y + 10 + 4 * i), (x + half, y + 10 + 4 * i), colour=INK)


def vcc(svg, x, y, label="+5V"):
    """Supply symbol: a bar at (x, y) with its label above."""
    svg.line((x - 8, y), (x + 8, y), colour=INK, width=2)
    svg.text(x, y - 5, label, size=11, anchor="middle")


def resistor_v(svg, x, y1, y2, label=None):
    mid = (y1 + y2) / 2
    svg.line((x, y1), (x, mid - 14))
    svg.line((x, mid + 14), (x, y2))
    svg.rect(x - 5, mid - 14, 10, 28)
    if label:
        svg.text(x + 9, mid + 4, label, size=11)


def ldr_v(svg, x, y1, y2):
    mid = (y1 + y2) / 2
    resistor_v(svg, x, y1, y2)
    svg.circle(x, mid, 19, fill="none")
    for dy in (-8, 2):  # light falling in from the left
        svg.line((x - 30, mid + dy - 8), (x - 16, mid + dy + 2), colour=INK, width=1.2)
        svg.poly([(x - 14, mid + dy + 4), (x - 20, mid + dy + 3), (x - 17, mid + dy - 2)])
    svg.text(x + 21, mid + 4, "LDR", size=11)


def led_v(svg, x, y1, y2, label="LED"):
    """LED pointing down (anode up), two arrows of emitted light to the right."""
    mid = (y1 + y2) / 2
    svg.line((x, y1), (x, mid - 8))
    svg.line((x, mid + 8), (x, y2))
    svg.poly([(x - 8, mid - 8), (x + 8, mid - 8), (x, mid + 6)], fill="#fff")
    svg.line((x - 8, mid + 7), (x + 8, mid + 7), colour=INK, width=2)
    for dy in (-6, 2):
        svg.line((x + 9, mid + dy), (x + 19, mid + dy + 8), colour=INK, width=1.2)
        svg.poly([(x + 21, mid + dy + 10), (x + 15, mid + dy + 9), (x + 19, mid + dy + 5)])
    if label:
        svg.text(x + 12, mid - 10, label, size=11)


def motor(svg, x, y, name):
    svg.circle(x, y, 22)
    svg.text(x, y + 6, "M", size=16, anchor="middle", weight="bold")
    svg.text(x, y + 40, name, size=12, anchor="middle")


def dip(svg, x, y, pins, n, pitch, name, sub, used=None, width=160):
    """A DIP package with pin 1 top left; returns pin number -> (x, y) of the pin's outer end."""
    half = n // 2
    h = (half - 1) * pitch + 48
    svg.rect(x, y - 24, width, h, fill="#f4f4f0", rx=4)
    svg.add(f'<path d="M {x + width / 2 - 10} {y - 24} a 10 10 0 0 0 20 0" fill="#fff" stroke="{INK}" '
            f'stroke-width="1.4"/>')
    svg.text(x + width / 2, y + h / 2 - 30, name, size=16, anchor="middle", weight="bold")
    svg.text(x + width / 2, y + h / 2 - 12, sub, size=11, anchor="middle")
    ends = {}
    for p in range(1, n + 1):
        left = p <= half
        py = y + ((p - 1) if left else (n - p)) * pitch
        colour = INK if used is None or p in used else DIM
        if left:
            svg.line((x - 30, py), (x, py), colour=colour, width=2)
            svg.text(x + 6, py + 4, pins[p], size=11, colour=colour)
            svg.text(x - 4, py - 4, str(p), size=9, anchor="end", colour=colour)
            ends[p] = (x - 30, py)
        else:
            svg.line((x + width, py), (x + width + 30, py), colour=colour, width=2)
            svg.text(x + width - 6, py + 4, pins[p], size=11, anchor="end", colour=colour)
            svg.text(x + width + 4, py - 4, str(p), size=9, colour=colour)
            ends[p] = (x + width + 30, py)
    return ends


def draw(out: Path):
    svg = Svg(1420, 960)
    svg.text(20, 32, "robocop wiring: ATmega16/32 (DIP-40), L293D, five LED-LDR line sensors",
             size=18, weight="bold")
    svg.text(20, 54, "Pins from firmware/pins.h. Pin numbers are the packages' (small figures). "
             "A label at a pin names the other end of its wire; wires that cross without a dot are not joined.",
             size=12)

    # --- ATmega16 -------------------------------------------------------------------------
    mcu = dip(svg, 590, TOP, MCU_PINS, 40, PITCH, "ATmega16", "(or ATmega32)", used=USED)
    for p, net in MCU_NETS.items():
        x, y = mcu[p]
        if p <= 20:
            svg.line((x, y), (x - 16, y))
            svg.text(x - 20, y + 4, net, size=11, anchor="end", colour=WIRE)
        else:
            svg.line((x, y), (x + 16, y))
            svg.text(x + 20, y + 4, net, size=11, colour=WIRE)

    # --- L293D and motors ------------------------------------------------------------------
    l293 = dip(svg, 170, TOP, L293_PINS, 16, PITCH, "L293D", "motor driver", width=140)
    for p, net in L293_NETS.items():
        x, y = l293[p]
        if p <= 8:
            svg.line((x, y), (x - 14, y))
            svg.text(x - 18, y + 4, net, size=11, anchor="end", colour=WIRE)
        else:
            svg.line((x, y), (x + 14, y))
            svg.text(x + 18, y + 4, net, size=11, colour=WIRE)
    # Left motor on OUT1 (3) / OUT2 (6), to the left of the chip.
    (x3, y3), (x6, y6) = l293[3], l293[6]
    mx = x3 - 85
    svg.line((x3, y3), (mx, y3), (mx, (y3 + y6) / 2 - 22))
    svg.line((x6, y6), (mx, y6), (mx, (y3 + y6) / 2 + 22))
    motor(svg, mx, (y3 + y6) / 2, "")
    svg.text(mx, y6 + 18, "left motor", size=12, anchor="middle")
    # Right motor on OUT3 (11) / OUT4 (14).
    (x11, y11), (x14, y14) = l293[11], l293[14]
    mx = x11 + 65
    svg.line((x14, y14), (mx, y14), (mx, (y11 + y14) / 2 - 22))
    svg.line((x11, y11), (mx, y11), (mx, (y11 + y14) / 2 + 22))
    motor(svg, mx, (y11 + y14) / 2, "")
    svg.text(mx, y11 + 18, "right motor", size=12, anchor="middle")
    svg.text(240, TOP + 7 * PITCH + 52, "IN1 high = forward, IN2 high = reverse (IN3/IN4 likewise);",
             size=11, anchor="middle")
    svg.text(240, TOP + 7 * PITCH + 67, "EN1/EN2: Timer1 fast PWM, 10-bit, 1953 Hz", size=11, anchor="middle")

    # --- 16 MHz crystal on XTAL2 (12) / XTAL1 (13) ---------------------------------------------
    (xa, ya), (xb, yb) = mcu[12], mcu[13]
    cx = 510
    svg.line((xa, ya), (cx, ya))
    svg.line((xb, yb), (cx, yb))
    svg.dot(cx, ya)
    svg.dot(cx, yb)
    svg.line((cx, ya), (cx, ya + 9))
    svg.line((cx, yb - 9), (cx, yb))
    svg.line((cx - 9, ya + 9), (cx + 9, ya + 9), colour=INK, width=2)
    svg.line((cx - 9, yb - 9), (cx + 9, yb - 9), colour=INK, width=2)
    svg.rect(cx - 6, ya + 12, 12, (yb - ya) - 24)
    svg.text(cx + 12, (ya + yb) / 2 + 4, "16 MHz", size=11)
    # 22 pF from each side of the crystal to ground.
    for (y, x_end) in ((ya, 410), (yb, 450)):
        svg.line((cx, y), (x_end + 30, y))
        svg.line((x_end + 30, y - 8), (x_end + 30, y + 8), colour=INK, width=2)
        svg.line((x_end + 24, y - 8), (x_end + 24, y + 8), colour=INK, width=2)
        svg.line((x_end + 24, y), (x_end, y))
        gnd(svg, x_end, y)
        svg.text(x_end + 27, y - 11, "22 pF", size=10, anchor="middle")

    # --- USB-serial adapter on PD0 (14) / PD1 (15) -------------------------------------------
    (x0, y0), (x1, y1) = mcu[14], mcu[15]
    bx, bw = 270, 130
    svg.rect(bx, y0 - 26, bw, (y1 - y0) + 70, fill="#eef4fb", rx=4)
    svg.text(bx + bw / 2, y0 - 32, "USB-serial adapter", size=12, anchor="middle", weight="bold")
    svg.text(bx + bw - 6, y0 + 4, "TX", size=11, anchor="end")
    svg.text(bx + bw - 6, y1 + 4, "RX", size=11, anchor="end")
    svg.text(bx + bw - 6, y1 + 32, "GND", size=11, anchor="end")
    svg.text(bx + 8, y0 + 24, "to the PC (USB)", size=11)
    svg.line((x0, y0), (bx + bw, y0))
    svg.line((x1, y1), (bx + bw, y1))
    svg.line((bx + bw, y1 + 28), (bx + bw + 30, y1 + 28))
    gnd(svg, bx + bw + 30, y1 + 28)
    svg.text((bx + bw + x0) / 2 + 10, y0 - 5, "RXD ← TX", size=10, anchor="middle", colour=WIRE)
    svg.text((bx + bw + x0) / 2 + 10, y1 - 5, "TXD → RX", size=10, anchor="middle", colour=WIRE)
    svg.text(bx, y1 + 62, "3.3 V adapter: level shifter on RXD", size=10)

    # --- Trigger driver on PD6 (20) ------------------------------------------------------------
    x6, y6 = mcu[20]
    svg.line((x6, y6), (x6 - 20, y6), (x6 - 20, y6 + 50), (480, y6 + 50))
    svg.rect(250, y6 + 28, 230, 44, fill="#fbf1ee", rx=4)
    svg.text(365, y6 + 46, "trigger driver → gun", size=12, anchor="middle", weight="bold")
    svg.text(365, y6 + 62, "transistor or relay; 50 ms high per shot", size=10, anchor="middle")

    # --- Failsafe LED on PD7 (21) ---------------------------------------------------------------
    x7, y7 = mcu[21]
    svg.line((x7, y7), (890, y7))
    svg.line((890, y7), (890, y7 + 4))
    resistor_v(svg, 890, y7 + 4, y7 + 44)
    led_v(svg, 890, y7 + 44, y7 + 76, label=None)
    gnd(svg, 890, y7 + 76)
    svg.text(910, y7 + 4, "failsafe LED: on while the motors are held stopped", size=11)

    # --- Five LED-LDR sensors on ADC0..4 = PA0..PA4 (pins 40..36) -------------------------------
    top, node, bottom = 350, 450, 560
    for i in range(5):                     # ADC i on pin 40 - i; ADC4 nearest the chip
        col = 930 + (4 - i) * 96
        xp, yp = mcu[40 - i]
        svg.line((xp, yp), (col - 28, yp), (col - 28, node), (col, node))
        svg.dot(col, node)
        svg.text((xp + col - 28) / 2 + 30 if i == 4 else col - 30, yp - 5, f"ADC{i}", size=10,
                 anchor="middle" if i == 4 else "start", colour=WIRE)
        vcc(svg, col, top)
        ldr_v(svg, col, top, node)
        resistor_v(svg, col, node, bottom, label="R")
        gnd(svg, col, bottom)
        # The sensor's LED, lighting the floor under the LDR.
        vcc(svg, col + 50, top)
        resistor_v(svg, col + 50, top, node - 12)
        led_v(svg, col + 50, node - 12, bottom - 20)
        svg.line((col + 50, bottom - 20), (col + 50, bottom))
        gnd(svg, col + 50, bottom)
        side = {0: " (left)", 4: " (right)"}.get(i, "")
        svg.text(col + 25, bottom + 44, f"sensor {i + 1}{side}", size=11, anchor="middle")
        svg.text(col + 25, bottom + 58, f"PA{i} · pin {40 - i}", size=10, anchor="middle", colour=WIRE)
    svg.text(1140, bottom + 84, "five LED-LDR line sensors, left to right = ADC0..ADC4", size=12,
             anchor="middle", weight="bold")
    svg.text(1140, bottom + 102, "more light on the LDR (the white line) → higher voltage → higher reading (0..1023)",
             size=11, anchor="middle")
    svg.text(1140, bottom + 117, "ADC reference: AVCC, 10-bit; AVCC and AREF at 5 V", size=11, anchor="middle")

    out.parent.mkdir(parents=True, exist_ok=True)
    svg.save(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/wiring.svg")
    draw(ap.parse_args().out)


if __name__ == "__main__":
    main()
