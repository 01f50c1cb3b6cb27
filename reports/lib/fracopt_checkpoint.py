"""Reads a fracopt checkpoint (format 1, docs/robustness.md) with the standard library only.

Use a copy: a run replaces its checkpoint every 10 wall minutes. The particle columns are
named in dem::Particles::for_each_column's order (src/dem/particles.cpp, as of 05d711c); a
checkpoint whose column count differs is refused rather than misread.
"""
import array
import struct

# dem::Particles::for_each_column: id, then the double columns, then the byte/int columns.
PARTICLE_COLUMNS = (
    'id', 'x', 'y', 'z', 'vx', 'vy', 'vz', 'wx', 'wy', 'wz', 'fx', 'fy', 'fz', 'tx', 'ty', 'tz',
    'radius', 'mass', 'age', 'drag_k', 'ufx', 'ufy', 'ufz', 'fext_x', 'fext_y', 'fext_z',
    'jx', 'jy', 'jz', 'x_ref', 'y_ref', 'z_ref', 'drag_relax', 'drag_relax_k',
    'fref_x', 'fref_y', 'fref_z', 'flref_x', 'flref_y', 'flref_z',
    'sleeping', 'quiet_steps', 'restless', 'wall_touch')

# dem::Face: bit f of wall_touch is set while a grain touches face f.
FACES = ('x-min', 'x-max', 'floor', 'top', 'z-min', 'z-max')


class Checkpoint:
    """The named records of one checkpoint file; `column(name)` gives a particle column."""

    def __init__(self, path):
        self._b = open(path, 'rb').read()
        _, _, n = struct.unpack_from('<IIQ', self._b, 16)
        o, end, self._rec = 32, 32 + n, {}
        while o < end:
            (ln,) = struct.unpack_from('<H', self._b, o)
            o += 2
            name = self._b[o:o + ln].decode()
            o += ln
            t, size, count = struct.unpack_from('<BIQ', self._b, o)
            o += 13
            self._rec[name] = (t, size, count, o)
            o += size * count
        # The byte and int columns sit where for_each_column puts them, or the order has changed.
        expect = {'radius': (1, 8), 'quiet_steps': (3, 4), 'sleeping': (3, 1), 'restless': (3, 1),
                  'wall_touch': (3, 1)}
        for name, kind in expect.items():
            rec = self._rec.get('dem.particles.column%d' % PARTICLE_COLUMNS.index(name))
            if rec is None or rec[:2] != kind:
                raise ValueError('%s: particle columns are not in for_each_column\'s order as of '
                                 '05d711c (%s)' % (path, name))

    def array(self, name):
        t, size, count, off = self._rec[name]
        code = {(1, 8): 'd', (3, 8): 'Q', (3, 4): 'I', (3, 1): 'B'}[(t, size)]
        a = array.array(code)
        a.frombytes(self._b[off:off + size * count])
        return a

    def column(self, name):
        return self.array('dem.particles.column%d' % PARTICLE_COLUMNS.index(name))

    def time(self):
        return self.array('time_s')[0]
