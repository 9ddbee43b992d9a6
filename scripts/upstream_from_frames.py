# pvbatch script: the water's level and speed ahead of the bow, from a transom run's frames, for runs
# written before the probe measured it (cases/transom/upstream_state.hpp does the same every sample now).
# The region is the probe's: 10-30 T ahead of the bow, at least 3 T from the far wall; the level is the
# mean over 2 T bins of the top three fluid particles' mean height plus dx/2 (close to, not the same as,
# the probe's free-surface rule), the speed the fluid's mean x-velocity there. T = 1 m.
# Usage: pvbatch upstream_from_frames.py RUN_DIR T0_s T1_s U_m_per_s DX_m   (the frames with T0 <= t <= T1)
import sys, glob, math
from paraview.simple import XMLUnstructuredGridReader
from paraview import servermanager as sm
from vtk.util.numpy_support import vtk_to_numpy as v2n
import numpy as np
run, t0, t1, U, dx = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
import xml.etree.ElementTree as ET
pvd = glob.glob(run + '/*.pvd')[0]
ds = [(float(e.get('timestep')), e.get('file')) for e in ET.parse(pvd).getroot().iter('DataSet')]
g = 9.81; T = 1.0
res = []
for t, f in ds:
    if t < t0 or t > t1: continue
    r = XMLUnstructuredGridReader(FileName=[run + '/' + f]); r.UpdatePipeline()
    d = sm.Fetch(r)
    pts = v2n(d.GetPoints().GetData()); typ = v2n(d.GetPointData().GetArray('Type'))
    vel = v2n(d.GetPointData().GetArray('Velocity'))
    fl = typ == 0
    x, y, u = pts[fl, 0], pts[fl, 1], vel[fl, 0]
    bow = pts[typ == 2, 0].max()
    a, b = bow + 10.0, min(bow + 30.0, pts[typ == 1, 0].max() - 3.0)
    lv = []
    for c in np.arange(a, b, 2.0):
        s = (x >= c) & (x < c + 2.0)
        if s.sum() > 3: lv.append(np.sort(y[s])[-3:].mean() + dx / 2)
    s = (x >= a) & (x < b)
    if not lv or not s.any(): continue
    res.append((t, np.mean(lv), u[s].mean()))
res = np.array(res)
deta, uu = res[:, 1].mean(), res[:, 2].mean()
print('%s: %d frames in [%g, %g] s: level ahead (10-30 T) %.3f T (min %.3f max %.3f), water speed there %.3f U; Fn_eff = (U-u)/sqrt(g(T+deta)) = %.3f of nominal %.3f' % (
    run.split('/')[-1], len(res), t0, t1, deta, res[:, 1].min(), res[:, 1].max(), uu / U, (U - uu) / math.sqrt(g * (T + deta)), U / math.sqrt(g * T)))
