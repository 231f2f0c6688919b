#!/usr/bin/env python3
"""Taylor impact FE reference with CalculiX (ccx 2.20): input generator, runner, parser.

Problems (SI units):
  axi   : axisymmetric Taylor bar, R0 = 3.2 mm, L0 = 32.4 mm, v0 = 227 m/s, 80 us
  strip : plane-strain Taylor strip, half-width 3.2 mm, L0 = 32.4 mm, same impact

Material: copper, rho 8930, E 117 GPa, nu 0.35, sigma_y0 0.4 GPa, linear
isotropic hardening H = 0.1 GPa (J2, rate independent, isothermal).

Set-up (see README.md for why):
  * 2D quadratic elements, full integration: CAX8 (axi) / CPE8 (strip).  ccx expands
    them internally into one layer of C3D20 bricks (a 2 deg wedge with cyclic MPCs for
    CAX, a slab with uz = 0 for CPE).  --element C3D20 builds that slab explicitly
    (strip only) and solves in the wall frame with *INITIAL CONDITIONS,TYPE=VELOCITY.
  * 2D models are solved in the inertial frame moving with the bar's initial velocity
    (Galilean change of frame): the bar starts at rest and the impact-face nodes get
    the prescribed axial displacement u = v0 * t (the rigid wall moving into the bar),
    lateral displacement free (frictionless).  This avoids *INITIAL CONDITIONS,
    TYPE=VELOCITY, which ccx 2.20 does not apply to expanded 2D elements.
    Final length = max(y + uy) - v0 * t.
  * Axis / symmetry plane x = 0: ux = 0.
  * Implicit *DYNAMIC (HHT, alpha default -0.05), NLGEOM; automatic increments (--auto,
    used for all results) or fixed (DIRECT).
  * --wall contact (penalty contact with a fixed row of elements) is experimental: it
    did not converge in ccx 2.20.

Usage:
  taylor_fe.py run   --problem axi --n 8 --element CAX8 --auto --dt 5e-8 --dtmax 2e-7 [--workdir DIR, default build/fe of this clone]
  taylor_fe.py write ...      (only write the .inp)
  taylor_fe.py parse ...      (re-read an existing run; same options / --job)
  taylor_fe.py table OUT.md RUN.json...   (markdown table)
Python 3 standard library only.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

R0 = 3.2e-3
L0 = 32.4e-3
V0 = 227.0
TEND = 80e-6
RHO = 8930.0
E = 117e9
NU = 0.35
SY0 = 0.4e9
HARD = 0.1e9


# ----------------------------------------------------------------------------
# mesh
# ----------------------------------------------------------------------------
def mesh2d(n, m, quadratic, bias=1.0):
    """Structured mesh of [0,R0] x [0,L0]; x = radial/lateral, y = axial,
    impact face at y = 0.  n elements across, m along.  bias>1 grades the
    axial element size so that elements near the impact face are smaller
    (ratio last/first = bias).  Returns nodes {id:(x,y)}, elements [(id,[nodes])],
    node sets."""
    def ycoords(npts_el):
        # element edge positions
        if abs(bias - 1.0) < 1e-12:
            edges = [L0 * j / m for j in range(m + 1)]
        else:
            q = bias ** (1.0 / (m - 1))
            h0 = L0 * (q - 1.0) / (q ** m - 1.0)
            edges = [0.0]
            for j in range(m):
                edges.append(edges[-1] + h0 * q ** j)
            edges[-1] = L0
        return edges

    yedges = ycoords(m)
    xedges = [R0 * i / n for i in range(n + 1)]
    nodes = {}
    if quadratic:
        # grid (2n+1) x (2m+1); id = 1 + I + J*(2n+1)
        NI = 2 * n + 1
        xs = []
        for i in range(n):
            xs += [xedges[i], 0.5 * (xedges[i] + xedges[i + 1])]
        xs.append(xedges[-1])
        ys = []
        for j in range(m):
            ys += [yedges[j], 0.5 * (yedges[j] + yedges[j + 1])]
        ys.append(yedges[-1])

        def nid(I, J):
            return 1 + I + J * NI
        elems = []
        used = set()
        eid = 0
        for j in range(m):
            for i in range(n):
                I, J = 2 * i, 2 * j
                conn = [nid(I, J), nid(I + 2, J), nid(I + 2, J + 2), nid(I, J + 2),
                        nid(I + 1, J), nid(I + 2, J + 1), nid(I + 1, J + 2), nid(I, J + 1)]
                eid += 1
                elems.append((eid, conn))
                used.update(conn)
        for J in range(len(ys)):
            for I in range(len(xs)):
                k = nid(I, J)
                if k in used:
                    nodes[k] = (xs[I], ys[J])
        top_y = ys[-1]
    else:
        NI = n + 1

        def nid(I, J):
            return 1 + I + J * NI
        elems = []
        eid = 0
        for j in range(m):
            for i in range(n):
                eid += 1
                elems.append((eid, [nid(i, j), nid(i + 1, j), nid(i + 1, j + 1), nid(i, j + 1)]))
        for J in range(m + 1):
            for I in range(n + 1):
                nodes[nid(I, J)] = (xedges[I], yedges[J])
    sets = {
        'FACE': sorted(k for k, (x, y) in nodes.items() if abs(y) < 1e-12),
        'AXIS': sorted(k for k, (x, y) in nodes.items() if abs(x) < 1e-12),
        'TOP': sorted(k for k, (x, y) in nodes.items() if abs(y - L0) < 1e-12),
        'SIDE': sorted(k for k, (x, y) in nodes.items() if abs(x - R0) < 1e-12),
    }
    return nodes, elems, sets


def write_set(f, kw, name, ids):
    f.write('%s, %s=%s\n' % (kw, 'NSET' if kw == '*NSET' else 'ELSET', name))
    for i in range(0, len(ids), 10):
        f.write(', '.join(str(k) for k in ids[i:i + 10]) + ',\n')


def is_quad(element):
    return element.upper() in ('CAX8', 'CAX8R', 'CPE8', 'CPE8R', 'C3D20', 'C3D20R')


def is_3d(element):
    return element.upper().startswith('C3D')


def slab3d(nodes, elems, thick):
    """Extrude the 2D 8-node mesh into one layer of 20-node bricks (z in [0,thick]).
    Layer k (z = 0, thick/2, thick) has node ids id2d + k*OFF3D; the mid layer only
    for 2D corner nodes.  Node ids of layer 0 equal the 2D ids."""
    global OFF3D
    OFF3D = max(nodes)   # compact numbering: ccx sizes its arrays by the largest node id
    corner = set()
    for _, c in elems:
        corner.update(c[:4])
    n3 = {}
    for k, (x, y) in nodes.items():
        n3[k] = (x, y, 0.0)
        n3[k + 2 * OFF3D] = (x, y, thick)
        if k in corner:
            n3[k + OFF3D] = (x, y, 0.5 * thick)
    e3 = []
    for eid, c in elems:
        b = c[:4]
        m = c[4:]
        conn = b + [q + 2 * OFF3D for q in b] + m + [q + 2 * OFF3D for q in m] + [q + OFF3D for q in b]
        e3.append((eid, conn))
    return n3, e3


def write_wall(f, args, nodes, elems):
    """Rigid wall for --wall contact: a row of 4-node elements below y = 0 whose
    nodes all move with the wall; frictionless penalty surface-to-surface contact
    between the bar's impact face + side (slave) and the wall top (master)."""
    nw, hw = 4 * args.n, 1e-3
    xw = 6.0 * R0
    base = max(nodes)
    wn = {}
    for i in range(nw + 1):
        wn[base + 1 + i] = (xw * i / nw, -hw)
        wn[base + 2 + nw + i] = (xw * i / nw, 0.0)
    f.write('*NODE, NSET=NWALL\n')
    for k in sorted(wn):
        f.write('%d, %.10e, %.10e, 0.0\n' % (k, wn[k][0], wn[k][1]))
    ebase = max(e for e, _ in elems)
    wtype = 'CAX4' if args.problem == 'axi' else 'CPE4'
    f.write('*ELEMENT, TYPE=%s, ELSET=EWALL\n' % wtype)
    for i in range(nw):
        f.write('%d, %d, %d, %d, %d\n' % (ebase + 1 + i, base + 1 + i, base + 2 + i,
                                        base + 3 + nw + i, base + 2 + nw + i))
    n, m = args.n, args.m
    f.write('*SURFACE, NAME=SBAR, TYPE=ELEMENT\n')
    for i in range(n):                       # bottom row, edge 1-2
        f.write('%d, S1\n' % (1 + i))
    if args.contact_side:
        for j in range(m):                   # outer column, edge 2-3 (roll-over onto the wall)
            f.write('%d, S2\n' % (n + j * n))
    f.write('*SURFACE, NAME=SWALL, TYPE=ELEMENT\n')
    for i in range(nw):
        f.write('%d, S3\n' % (ebase + 1 + i))
    if args.contact_type == 's2s':
        f.write('*CONTACT PAIR, INTERACTION=SI, TYPE=SURFACE TO SURFACE\nSBAR, SWALL\n')
        f.write('*SURFACE INTERACTION, NAME=SI\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n%.4e\n'
                % args.penalty)
    else:
        f.write('*CONTACT PAIR, INTERACTION=SI, TYPE=NODE TO SURFACE\nSBAR, SWALL\n')
        f.write('*SURFACE INTERACTION, NAME=SI\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n'
                '%.4e, %.4e\n' % (args.penalty, 1e6))


OFF3D = None   # node-id offset between the z-layers of the 3D slab (set by slab3d)


def write_inp(path, args):
    quad = is_quad(args.element)
    nodes, elems, sets = mesh2d(args.n, args.m, quad, args.bias)
    three_d = is_3d(args.element)
    nframes = args.frames
    ninc = int(round(TEND / args.dt))
    freq = max(1, ninc // nframes)
    with open(path, 'w') as f:
        f.write('** Taylor impact, problem %s, generated by bench/fe/taylor_fe.py\n' % args.problem)
        f.write('** %s\n' % json.dumps(vars(args)))
        if three_d:
            if args.problem != 'strip' or not quad:
                raise SystemExit('3D slab (C3D20/C3D20R) only implemented for --problem strip')
            n3, e3 = slab3d(nodes, elems, args.thick)
            f.write('*NODE, NSET=NALL\n')
            for k in sorted(n3):
                f.write('%d, %.10e, %.10e, %.10e\n' % ((k,) + n3[k]))
            f.write('*ELEMENT, TYPE=%s, ELSET=EALL\n' % args.element.upper())
            for eid, conn in e3:
                f.write('%d, %s\n' % (eid, ', '.join(str(c) for c in conn[:15])))
                f.write('%s\n' % ', '.join(str(c) for c in conn[15:]))
            for name in ('FACE', 'AXIS', 'TOP', 'SIDE'):
                ids = sorted(k + l * OFF3D for k in sets[name] for l in (0, 1, 2) if k + l * OFF3D in n3)
                write_set(f, '*NSET', name, ids)
            write_set(f, '*NSET', 'FACE0', sets['FACE'])
        else:
            f.write('*NODE, NSET=NALL\n')
            for k in sorted(nodes):
                x, y = nodes[k]
                f.write('%d, %.10e, %.10e, 0.0\n' % (k, x, y))
            f.write('*ELEMENT, TYPE=%s, ELSET=EALL\n' % args.element.upper())
            for eid, conn in elems:
                f.write('%d, %s\n' % (eid, ', '.join(str(c) for c in conn)))
            for name in ('FACE', 'AXIS', 'TOP', 'SIDE'):
                write_set(f, '*NSET', name, sets[name])
            if args.wall == 'contact':
                write_wall(f, args, nodes, elems)
        f.write('*MATERIAL, NAME=CU\n*ELASTIC\n%.6e, %.4f\n*DENSITY\n%.4f\n' % (E, NU, RHO))
        f.write('*PLASTIC\n')
        for ep in (0.0, 1.0, 2.0, 3.0, 5.0, 10.0):
            f.write('%.6e, %.3f\n' % (SY0 + HARD * ep, ep))
        for es in (['EALL', 'EWALL'] if args.wall == 'contact' else ['EALL']):
            if args.problem == 'strip' and not three_d:
                f.write('*SOLID SECTION, ELSET=%s, MATERIAL=CU\n%.6e\n' % (es, args.thick))
            else:
                f.write('*SOLID SECTION, ELSET=%s, MATERIAL=CU\n' % es)
        f.write('*AMPLITUDE, NAME=RAMP\n0.0, 0.0, %.10e, 1.0\n' % TEND)
        f.write('*BOUNDARY\nAXIS, 1, 1, 0.0\n')
        if args.wall == 'contact':
            f.write('NWALL, 1, 1, 0.0\n')
        if three_d:
            # plane strain: uz = 0 everywhere; wall frame: face uy = 0, bar starts at -v0
            f.write('NALL, 3, 3, 0.0\nFACE, 2, 2, 0.0\n')
            f.write('*INITIAL CONDITIONS, TYPE=VELOCITY\nNALL, 2, %.6e\n' % (-V0))
        if not args.direct:
            # time points for output (model definition section)
            f.write('*TIME POINTS, NAME=TP\n')
            tps = [TEND * (k + 1) / nframes for k in range(nframes)]
            for i in range(0, len(tps), 8):
                f.write(', '.join('%.8e' % t for t in tps[i:i + 8]) + '\n')
        f.write('*STEP, NLGEOM, INC=10000000\n')
        alpha = ', ALPHA=%g' % args.alpha if args.alpha is not None else ''
        if args.direct:
            f.write('*DYNAMIC, DIRECT%s\n%.6e, %.6e\n' % (alpha, args.dt, TEND))
        else:
            f.write('*DYNAMIC%s\n%.6e, %.6e, %.6e, %.6e\n' % (
                alpha, args.dt, TEND, args.dt / 64.0, args.dtmax or args.dt * 4))
        if not three_d:
            # moving (bar) frame: the wall moves into the bar at v0
            f.write('*BOUNDARY, AMPLITUDE=RAMP\n%s, 2, 2, %.10e\n' % (
                'NWALL' if args.wall == 'contact' else 'FACE', V0 * TEND))
        sel = ('FREQUENCY=%d' % freq) if args.direct else 'TIME POINTS=TP'
        f.write('*NODE FILE, %s\nU\n' % sel)
        f.write('*EL FILE, %s\nPEEQ\n' % sel)
        if args.wall == 'contact':
            f.write('*NODE PRINT, NSET=NWALL, TOTALS=ONLY, %s\nRF\n' % sel)
        else:
            f.write('*NODE PRINT, NSET=%s, %s\nRF\n' % ('FACE0' if three_d else 'FACE', sel))
        f.write('*EL PRINT, ELSET=EALL, %s\nPEEQ\n' % sel)
        f.write('*END STEP\n')
    return nodes, sets


# ----------------------------------------------------------------------------
# parsers
# ----------------------------------------------------------------------------
def _fw(line, start, width, count):
    out = []
    for k in range(count):
        s = line[start + k * width:start + (k + 1) * width]
        out.append(float(s))
    return out


def parse_frd(path):
    """ASCII .frd: returns coords {node:(x,y,z)} and list of frames
    [{'time':t, 'U':{node:(ux,uy,uz)}, 'PEEQ':{node:v}}]."""
    coords = {}
    frames = []
    cur = None
    block = None
    with open(path) as f:
        for line in f:
            if line.startswith('    2C'):
                block = 'coords'
                continue
            if line.startswith('  100C'):
                tok = line[12:].split()
                t = float(tok[0])
                if cur is None or abs(cur['time'] - t) > 1e-15:
                    cur = {'time': t}
                    frames.append(cur)
                block = 'res?'
                continue
            if line.startswith(' -4'):
                name = line.split()[1]
                block = name
                cur.setdefault(name, {})
                continue
            if line.startswith(' -3'):
                block = None
                continue
            if line.startswith(' -1') and block:
                nid = int(line[3:13])
                if block == 'coords':
                    coords[nid] = tuple(_fw(line, 13, 12, 3))
                elif block == 'DISP':
                    cur['DISP'][nid] = tuple(_fw(line, 13, 12, 3))
                elif block == 'PE':
                    cur['PE'][nid] = _fw(line, 13, 12, 1)[0]
    return coords, frames


def parse_dat(path):
    """.dat: returns list of frames {'time', 'RF':{node:(fx,fy,fz)}, 'PEEQmax'}"""
    frames = {}
    mode = None
    t = None
    rx = re.compile(r'^\s*(forces|total force|equivalent plastic strain).*time\s+([-+0-9.Ee]+)')
    with open(path) as f:
        for line in f:
            m = rx.match(line)
            if m:
                mode = {'forces': 'RF', 'total force': 'TOT'}.get(m.group(1), 'PEEQ')
                t = float(m.group(2))
                fr = frames.setdefault(t, {'time': t, 'RF': {}, 'PEEQmax': 0.0, 'PEEQelem': None})
                continue
            s = line.split()
            if not s or mode is None:
                continue
            try:
                vals = [float(v) for v in s]
            except ValueError:
                mode = None if not line.strip() == '' else mode
                continue
            if mode == 'TOT' and len(vals) == 3:
                fr['RF'][0] = tuple(vals)
            elif mode == 'RF' and len(vals) == 4:
                fr['RF'][int(vals[0])] = tuple(vals[1:])
            elif mode == 'PEEQ' and len(vals) == 3:
                if vals[2] > fr['PEEQmax']:
                    fr['PEEQmax'] = vals[2]
                    fr['PEEQelem'] = int(vals[0])
    return [frames[k] for k in sorted(frames)]


def face_edges(elems, face, quad):
    """Face-element edges on the impact face: list of (nodeA, [mid], nodeB)."""
    out = []
    for _, c in elems:
        pairs = [(c[0], c[1], c[4] if quad else None)]
        for a, b, mid in pairs:
            if a in face and b in face:
                out.append((a, mid, b))
    return out


def measure(args, workdir):
    job = os.path.join(workdir, args.job)
    coords, frames = parse_frd(job + '.frd')
    dat = parse_dat(job + '.dat')
    quad = is_quad(args.element)
    nodes2d, elems, sets = mesh2d(args.n, args.m, quad, args.bias)
    face = set(sets['FACE'])
    edges = face_edges(elems, face, quad)
    hist = []
    datby = {round(d['time'] * 1e12): d for d in dat}
    moving = not is_3d(args.element)
    for fr in frames:
        t = fr['time']
        U = fr.get('DISP', {})
        if not U:
            continue
        ywall = V0 * t if moving else 0.0
        ymax = -1e9
        xface = 0.0
        xnear = 0.0
        ymin_other = 1e9
        for k, (x, y) in nodes2d.items():
            if k not in U:
                continue
            ux, uy, _ = U[k]
            X, Y = x + ux, y + uy
            ymax = max(ymax, Y)
            if k in face:
                xface = max(xface, X)
            else:
                ymin_other = min(ymin_other, Y)
            if Y - ywall < 1e-5:        # within 0.01 mm of the wall
                xnear = max(xnear, X)
        peeq_nodal = max(fr.get('PE', {0: 0.0}).values())
        d = datby.get(round(t * 1e12))
        rec = {'t_us': t * 1e6, 'L_mm': (ymax - ywall) * 1e3,
               'Rf_mm': (xnear if args.wall == 'contact' else xface) * 1e3,
               'Rf_face_nodes_mm': xface * 1e3, 'Rf_within_10um_mm': xnear * 1e3,
               'peeq_nodal': peeq_nodal,
               # how far the lowest non-face node is below the wall (negative: above)
               'penetration_mm': (ywall - ymin_other) * 1e3}
        if d and d['RF'] and args.wall == 'contact':
            rec['peeq_ip'] = d['PEEQmax']
            rec['RF_total_N'] = sum(v[1] for v in d['RF'].values())
        elif d and d['RF']:
            rec['peeq_ip'] = d['PEEQmax']
            sgn = 1.0 if moving else -1.0   # compressive wall force = +1
            F = {k: sgn * v[1] for k, v in d['RF'].items()}
            rec['RF_total_N'] = sum(F.values())
            # wall-force resultant of each face-element edge (corner nodes shared
            # half/half with the neighbour edge): negative = the wall pulls
            res = []
            for a, mid, b in edges:
                r = 0.5 * (F.get(a, 0.0) + F.get(b, 0.0)) + (F.get(mid, 0.0) if mid else 0.0)
                res.append(r)
            rec['edge_min_N'] = min(res)
            rec['edge_max_N'] = max(res)
            rec['n_edge_tensile'] = sum(1 for r in res if r < 0)
            rec['n_edges'] = len(res)
        hist.append(rec)
    return hist


# ----------------------------------------------------------------------------
def table(argv):
    """taylor_fe.py table OUT.md JSON...: markdown table of finished runs."""
    out, files = argv[0], argv[1:]
    rows = {'axi': [], 'strip': []}
    for fn in files:
        if not os.path.exists(fn):
            print('missing', fn)
            continue
        with open(fn) as f:
            d = json.load(f)
        rows[d['problem']].append(d)
    lines = []
    title = {'axi': 'Problem A: axisymmetric Taylor bar (R0 3.2 mm, L0 32.4 mm, 227 m/s)',
             'strip': 'Problem B: plane-strain Taylor strip (half-width 3.2 mm, L0 32.4 mm, 227 m/s)'}
    for prob in ('axi', 'strip'):
        if not rows[prob]:
            continue
        lines.append('### ' + title[prob])
        lines.append('')
        lines.append('| mesh (across x along) | element | increments | L (mm) | Rf (mm) | max PEEQ (int. pt) | '
                     'max PEEQ (nodal) | wall time (s) | reached (us) | min edge wall force (N) |')
        lines.append('|---|---|---|---|---|---|---|---|---|---|')
        for d in sorted(rows[prob], key=lambda d: (d.get('wall', 'bc'), d['element'], d['n'], -(d.get('dtmax') or 0))):
            fin = d['final'] or {}
            if not fin or fin.get('L_mm', 1e9) > 1e3:
                lines.append('| %d x %d | %s%s | failed: %s | | | | | | | |' % (
                    d['n'], d['m'], d['element'], ' + contact wall' if d.get('wall') == 'contact' else '',
                    d.get('status', '')[:80].replace('|', '/')))
                continue
            inc = ('auto, dtmax %g s' % (d.get('dtmax') or 4 * d['dt'])) if d['auto'] else 'fixed %g s' % d['dt']
            inc += ', %d incs' % d.get('n_inc', 0)
            lines.append('| %d x %d | %s%s | %s | %.3f | %.3f | %s | %.3f | %s | %.2f | %s |' % (
                d['n'], d['m'], d['element'], ' + contact wall' if d.get('wall') == 'contact' else '', inc, fin.get('L_mm', float('nan')),
                fin.get('Rf_mm', float('nan')),
                '%.3f' % fin['peeq_ip'] if 'peeq_ip' in fin else 'n/a', fin.get('peeq_nodal', float('nan')),
                '%.0f' % d['wall_s'] if d.get('wall_s') else '-', fin.get('t_us', 0.0),
                '%.1f' % min([h['edge_min_N'] for h in d['history'] if 'edge_min_N' in h] or [float('nan')])))
        lines.append('')
    lines.append('min edge wall force: the most tensile face-edge resultant of the wall reaction over the '
                 'output times (negative = the wall pulls), in N for the model (2-degree wedge for CAX, '
                 '0.1 mm thick slab for CPE; for C3D20 only the z = 0 node layer is counted). '
                 'Generated by taylor_fe.py table; see results.md and README.md.')
    with open(out, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    if len(sys.argv) > 1 and sys.argv[1] == 'table':
        return table(sys.argv[2:])
    p.add_argument('action', choices=['write', 'run', 'parse', 'table'])
    p.add_argument('--problem', choices=['axi', 'strip'], required=True)
    p.add_argument('--n', type=int, required=True, help='elements across radius / half-width')
    p.add_argument('--m', type=int, default=None, help='elements along the length (default round(n*L0/R0))')
    p.add_argument('--element', default=None, help='CAX8 (axi default), CPE8 (strip default), C3D20 (strip, 3D slab), CAX8R, CAX4, ...')
    p.add_argument('--dt', type=float, default=5e-8, help='(initial) time increment [s]')
    p.add_argument('--dtmax', type=float, default=None)
    p.add_argument('--auto', action='store_true', help='automatic incrementation (default: DIRECT fixed increments)')
    p.add_argument('--alpha', type=float, default=None, help='HHT alpha (ccx default -0.05)')
    p.add_argument('--bias', type=float, default=1.0, help='axial grading: ratio of top to face element length')
    p.add_argument('--frames', type=int, default=8, help='number of output frames')
    p.add_argument('--wall', choices=['bc', 'contact'], default='bc',
                   help='rigid wall as boundary condition on the face nodes (default) or penalty contact')
    p.add_argument('--penalty', type=float, default=1e14, help='contact slope [Pa/m] for --wall contact')
    p.add_argument('--contact-type', choices=['s2s', 'n2s'], default='s2s')
    p.add_argument('--contact-side', action='store_true', help='also put the side surface in the contact')
    p.add_argument('--thick', type=float, default=1e-4, help='plane-strain thickness (any value; results per unit)')
    p.add_argument('--workdir', default=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'build', 'fe'))
    p.add_argument('--job', default=None)
    p.add_argument('--timeout', type=float, default=1500.0)
    args = p.parse_args()
    if args.element is None:
        args.element = 'CAX8' if args.problem == 'axi' else 'CPE8'
    if args.m is None:
        args.m = int(round(args.n * L0 / R0))
    args.direct = not args.auto
    if args.job is None:
        args.job = '%s_%s_n%d_dt%g%s%s' % (args.problem, args.element.upper(), args.n, args.dt,
                                          '_auto' if args.auto else '',
                                          '_contact' if args.wall == 'contact' else '')
    os.makedirs(args.workdir, exist_ok=True)
    inp = os.path.join(args.workdir, args.job + '.inp')
    action = args.action
    del args.action
    if action in ('write', 'run'):
        write_inp(inp, args)
        print('wrote', inp)
    wall = None
    status = ''
    if action == 'run':
        env = dict(os.environ, OMP_NUM_THREADS='1', CCX_NPROC_STIFFNESS='1',
                   CCX_NPROC_EQUATION_SOLVER='1', CCX_NPROC_RESULTS='1')
        t0 = time.time()
        with open(os.path.join(args.workdir, args.job + '.log'), 'w') as log:
            try:
                r = subprocess.run(['ccx', '-i', args.job], cwd=args.workdir, env=env,
                                   stdout=log, stderr=subprocess.STDOUT, timeout=args.timeout)
                status = 'rc=%d' % r.returncode
            except subprocess.TimeoutExpired:
                status = 'timeout'
        wall = time.time() - t0
        with open(os.path.join(args.workdir, args.job + '.log')) as log:
            txt = log.read()
        if 'Job finished' not in txt:
            status += ' (not finished)'
            tail = [l for l in txt.splitlines() if '*ERROR' in l or 'ERROR' in l][-3:]
            if tail:
                status += ' ' + ' | '.join(tail)
    if action in ('run', 'parse'):
        hist = measure(args, args.workdir)
        for h in hist:
            print(json.dumps({k: (round(v, 5) if isinstance(v, float) else v) for k, v in h.items()}))
        jpath = os.path.join(args.workdir, args.job + '.json')
        if action == 'parse' and os.path.exists(jpath):
            with open(jpath) as f:
                old = json.load(f)
            wall, status = old.get('wall_s'), old.get('status', '')
        n_inc = 0
        sta = os.path.join(args.workdir, args.job + '.sta')
        if os.path.exists(sta):
            with open(sta) as f:
                n_inc = len(set(l.split()[1] for l in f if re.match(r'^\s+1\s+\d+\s+\d+\s', l)))
        res = {'n_inc': n_inc, 'wall': args.wall, 'problem': args.problem, 'n': args.n, 'm': args.m, 'element': args.element.upper(),
               'dt': args.dt, 'dtmax': args.dtmax, 'auto': args.auto, 'alpha': args.alpha, 'bias': args.bias,
               'wall_s': wall, 'status': status, 'final': hist[-1] if hist else None,
               'history': hist}
        with open(jpath, 'w') as f:
            json.dump(res, f, indent=1)
        if hist:
            fin = hist[-1]
            print('RESULT %s n=%d %s t=%.2f us L=%.3f mm Rf=%.3f mm PEEQmax(ip)=%s wall=%s %s' % (
                args.problem, args.n, args.element.upper(), fin['t_us'], fin['L_mm'], fin['Rf_mm'],
                '%.3f' % fin['peeq_ip'] if 'peeq_ip' in fin else 'n/a',
                '%.0fs' % wall if wall else '-', status))
        else:
            print('RESULT no frames', status)


if __name__ == '__main__':
    main()
