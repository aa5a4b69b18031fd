#!/usr/bin/env python3
"""Regenerate the oracle numbers in tests/fixtures/oracle/.

Builds ../shared/oracle (the gfortran reconstruction of FROUDE) in a scratch
copy and runs it:
- the reference cases: for every 10 s of flight up to 3 hours, the oracle's
  altitude, gas and film temperature and venting state in SI (compared with
  ascent by tests/acceptance/oracle_test.cpp);
- hidden-effect flights: case (a) or (b) with one effect switched on through
  FROUDE's own inputs (an .RFV drag model, a .CMV coefficient, the deck's free
  lift, payload, balloon weight, launch pressure or sounding (its temperatures, its tropopause), a control-file switch), sampled every 36 s over the first 90 minutes (3 hours for gas_ir, the two readings, the albedo and the three _3h cases) (noise-free; the test
  adds the noise). tests/acceptance/hidden_effect_test.cpp diagnoses them
  against the nominal case, so the generator is not the code under test.

usage: tools/oracle_reference.py [path/to/shared/oracle]
"""
import csv, os, shutil, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
oracle = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, '..', '..', 'shared', 'oracle'))
out_dir = os.path.join(here, '..', 'tests', 'fixtures', 'oracle')
CASES = ['a_night_constcd', 'b_day_constcd', 'c_day_agas_frv', 'c_night_agas_frv', 'a_gn1_carlson']
FT, LB = 0.3048, 0.45359237

with tempfile.TemporaryDirectory() as tmp:
    work = os.path.join(tmp, 'oracle')
    shutil.copytree(oracle, work, ignore=shutil.ignore_patterns('bin', 'out'))
    for root, dirs, files in os.walk(work):
        for f in dirs + files:
            os.chmod(os.path.join(root, f), 0o755)
    subprocess.run(['make', '-s', 'all'], cwd=work, check=True)
    cases = os.path.join(work, 'cases')
    os.makedirs(os.path.join(cases, 'out'), exist_ok=True)
    subprocess.run([sys.executable, 'make_cases.py'], cwd=cases, check=True, stdout=subprocess.DEVNULL)
    for case in CASES:
        with open(os.path.join(cases, case + '.ctl')) as ctl:
            subprocess.run([os.path.join(work, 'bin', 'froude')], cwd=cases, stdin=ctl, check=True,
                           stdout=subprocess.DEVNULL)
        rows = list(csv.DictReader(open(os.path.join(cases, 'out', case + '.csv'))))
        dest = os.path.join(out_dir, case + '.ref.csv')
        with open(dest, 'w') as o:
            o.write('# FROUDE (../shared/oracle) case %s, every 10 s of flight, SI; regenerate with tools/oracle_reference.py\n' % case)
            o.write('time_s,altitude_m,gas_temperature_K,film_temperature_K,gas_mass_kg,venting\n')
            next_t = 0.0
            for r in rows:
                if r['phase'].strip() != '1':
                    continue
                t = float(r['t_s'])
                if t > 10800.0:
                    break
                if t >= next_t - 1e-9:
                    o.write('%.2f,%.4f,%.5f,%.5f,%.6f,%s\n' % (t, float(r['alt_ft']) * FT, float(r['tgas_R']) / 1.8,
                            float(r['tfilm_R']) / 1.8, float(r['wgas_lb']) * LB, r['ivent'].strip()))
                    next_t = 10.0 * (int(t // 10.0) + 1)
        print('wrote', os.path.relpath(dest))

    # FINDCD on the variable-CD night case (c'), as run_cases.sh does: the
    # FROUDE table sampled every 90 s, closure 2E-4, CD from 0.5 by 0.125.
    subprocess.run([sys.executable, os.path.join(work, 'tools', 'sample_fly.py'),
                    os.path.join(cases, 'out', 'c_night_agas_frv.csv'), 'night.fly', 'findcd_c.fly', '90', '6500'],
                   cwd=cases, check=True, stdout=subprocess.DEVNULL)
    deck = open(os.path.join(cases, 'findcd_c.fly')).read().replace('2.0000000000E-03   ERR', '2.0000000000E-04   ERR')
    open(os.path.join(cases, 'findcd_c.fly'), 'w').write(deck)
    open(os.path.join(out_dir, 'findcd_c.fly'), 'w').write(deck)
    with open(os.path.join(cases, 'findcd_c.ctl')) as ctl:
        subprocess.run([os.path.join(work, 'bin', 'findcd')], cwd=cases, stdin=ctl, check=True,
                       stdout=subprocess.DEVNULL)
    with open(os.path.join(out_dir, 'findcd_c.ref.csv'), 'w') as o:
        o.write('# FINDCD (../shared/oracle) on findcd_c.fly: interval, RN, FRD, VB, CD; regenerate with tools/oracle_reference.py\n')
        o.write('t0_s,t1_s,reynolds_number,froude_number,fractional_volume,drag_coefficient\n')
        for r in csv.DictReader(open(os.path.join(cases, 'out', 'findcd_c.csv'))):
            o.write('%s,%s,%s,%s,%s,%s\n' % tuple(r[k].strip() for k in ('t_start_s', 't_end_s', 'rn', 'frd', 'vb', 'cd')))
    print('wrote', os.path.relpath(os.path.join(out_dir, 'findcd_c.ref.csv')))

    # Hidden effects through FROUDE's inputs: name, deck, rfv lines, cmv values, free lift
    hidden_dir = os.path.join(out_dir, 'hidden')
    os.makedirs(hidden_dir, exist_ok=True)
    ones = [1.0] * 11 + [1.0, 1.0, 1.0, 0.5, 0.01]
    def cmv(changes):
        values = list(ones)
        for index, value in changes.items():
            values[index] = value
        return values
    HIDDEN = [
        # drag.froude: CD = 0.8*(Fr/0.05)**0.3 as one power term
        ('drag_froude', 'night.fly', [(0.8 * 0.05 ** -0.3, 0.0, 0.3, 0.0)], None, None, False),
        # drag.reynolds: CD = 0.8*(Re/1E7)**0.1, referred to another Re than the
        # effect's 3E6, so that it is drag.reynolds with drag.scale (0.887);
        # FROUDE's 0.5 s steps stop here too, so its 2 s settings
        ('drag_reynolds', 'night.fly', [(0.8 * 1e7 ** -0.1, 0.1, 0.0, 0.0)], None, None, True),
        # two drag laws at once, each referred to another value than the
        # catalog's: CD = 0.8*(Fr/0.2)**0.3*(VB/0.5)**-0.3, drag.froude 0.3 and
        # drag.fractional_volume -0.3 with drag.scale 0.869
        ('drag_froude_fv', 'night.fly', [(0.8 * 0.2 ** -0.3 * 0.5 ** 0.3, 0.0, 0.3, -0.3)], None, None, False),
        # convection.gas_film: GN1 = 0.5
        ('convection_gas_film', 'night.fly', None, cmv({11: 0.5}), None, False),
        # film_ir: CQ3 = CQ5 = 1.5
        ('film_ir', 'night.fly', None, cmv({2: 1.5, 4: 1.5}), None, False),
        # film_ir_emission: CQ5 = 1.4 alone; film_ir_absorption: CQ3 = 0.7 alone
        # (the seed sets AR = ER, L1564 and L2442, so the .GAF's AYR changes nothing
        # and its EYR scales Q3 and Q5 together, as film_ir does)
        ('film_ir_emission', 'night.fly', None, cmv({4: 1.4}), None, False),
        ('film_ir_absorption', 'night.fly', None, cmv({2: 0.7}), None, False),
        # free_lift: FL = 0.27 instead of 0.30
        ('free_lift', 'night.fly', None, None, 0.27, False),
        # convection.film_air: GN2 = GN3 = 2 (with 0.5 s steps FROUDE halves below 0.5 s
        # and stops, as for case a_gn1_carlson: this one uses its 2 s settings)
        ('convection_film_air', 'night.fly', None, cmv({12: 2.0, 13: 2.0}), None, True),
        # the nominal flights themselves (no hidden effect)
        ('none_night', 'night.fly', None, None, None, False),
    ]
    # gas_ir: the seed's own switch, AGAS = 1 (control line 7), at night, over
    # 3 hours (over the first 90 minutes its misfit falls steadily from off to on)
    AGAS_ON = {'gas_ir'}
    # venting_energy: the open-system flow work while venting, the seed's
    # uncertain reading (KVENT = 1, control line 9), over 3 hours (float at 1.8 h)
    KVENT_ON = {'venting_energy'}
    # reflected_solar_at_night: Q6 and Q9 zero while the sun is down, the
    # other uncertain reading (KQ6 = 1), over 3 hours
    KQ6_ON = {'reflected_solar_at_night'}
    DURATION_S = {'gas_ir': 10800.0, 'venting_energy': 10800.0, 'reflected_solar_at_night': 10800.0}
    HIDDEN.insert(5, ('gas_ir', 'night.fly', None, None, None, False))
    HIDDEN.insert(6, ('venting_energy', 'night.fly', None, None, None, False))
    HIDDEN.insert(7, ('reflected_solar_at_night', 'night.fly', None, None, None, False))
    # over 3 hours, where the misfit has narrow valleys at float and the fits
    # from nominal went the wrong way (QA): CQ3 = 0.7, GN2 = GN3 = 0.5, and
    # the sounding 5 K warmer above the launch (QA's tall+5b)
    HIDDEN.append(('film_ir_absorption_3h', 'night.fly', None, cmv({2: 0.7}), None, False))
    HIDDEN.append(('convection_film_air_3h', 'night.fly', None, cmv({12: 0.5, 13: 0.5}), None, False))
    HIDDEN.append(('air_temperature_3h', 'night.fly', None, None, None, False))
    for name in ('film_ir_absorption_3h', 'convection_film_air_3h', 'air_temperature_3h'):
        DURATION_S[name] = 10800.0
    # nothing hidden over 5 hours: the two models drift apart at float (10.5 m rms)
    DURATION_S['none_night_5h'] = 18000.0
    HIDDEN.append(('none_night_5h', 'night.fly', None, None, None, False))
    # Input errors through the deck itself: payload_mass, WP (value 9) 5 % over
    # the 2000 lb entered (FROUDE fills for FL of the true gross load);
    # balloon_mass, WB (value 8) 10 % over, on the day deck;
    # launch_pressure, PO (value 14) 10 mb under the 871.9 mb entered;
    # air_temperature, every sounding level above the launch site 3 K warmer
    DECK_EDITS = {
        'payload_mass': lambda lines: lines.__setitem__(9, '%-18.10E WP' % (1.05 * float(lines[9].split()[0]))),
        'balloon_mass': lambda lines: lines.__setitem__(8, '%-18.10E WB' % (1.10 * float(lines[8].split()[0]))),
        'launch_pressure': lambda lines: lines.__setitem__(14, '%-18.10E PO' % (float(lines[14].split()[0]) - 10.0)),
        'air_temperature': lambda lines: [lines.__setitem__(i, '%10.5f %9.4f' % (float(lines[i].split()[0]),
                                          float(lines[i].split()[1]) + 3.0)) for i in range(30, 59)],
        # (level 2, 750 m above the launch, only 3 K: FROUDE's steps fail on
        # the 5 K inversion there)
        'air_temperature_3h': lambda lines: [lines.__setitem__(i, '%10.5f %9.4f' % (float(lines[i].split()[0]),
                                             float(lines[i].split()[1]) + (3.0 if i == 30 else 5.0))) for i in range(30, 59)],
        # tropopause: 2 km higher, the lapse rate of 6.5 K/km going on from 11 to 13 km
        # (203.65 K where the deck has 216.65 K; its 15 km level as it is)
        'tropopause': lambda lines: [lines.__setitem__(i, '%10.5f %9.4f' % (13.0, 203.65)) for i in range(30, 59)
                                     if abs(float(lines[i].split()[0]) - 13.0) < 1e-6],
    }
    HIDDEN.insert(7, ('payload_mass', 'night.fly', None, None, None, False))
    HIDDEN.insert(8, ('air_temperature', 'night.fly', None, None, None, False))
    HIDDEN.append(('balloon_mass', 'day.fly', None, None, None, False))
    HIDDEN.append(('launch_pressure', 'night.fly', None, None, None, False))
    HIDDEN.append(('tropopause', 'night.fly', None, None, None, False))
    # albedo: CQ6 = 4 on the day deck over 3 hours, a bright cloud deck below
    # (RL 0.53 for the latitude model's 0.13, on the film; Q9 is off with AGAS = 0)
    HIDDEN.append(('albedo', 'day.fly', None, cmv({5: 4.0}), None, False))
    DURATION_S['albedo'] = 10800.0
    for name, deck, terms, cmv_values, free_lift, coarse in HIDDEN:
        lines = open(os.path.join(cases, deck)).read().splitlines()
        if free_lift is not None:
            lines[11] = '%-18.10E FL' % free_lift
        if name in DECK_EDITS:
            DECK_EDITS[name](lines)
        open(os.path.join(cases, 'h_' + name + '.fly'), 'w').write('\n'.join(lines) + '\n')
        rfv = 'cd_const.rfv'
        if terms:
            rfv = 'h_' + name + '.rfv'
            with open(os.path.join(cases, rfv), 'w') as o:
                o.write('hidden %s\n%d\n' % (name, len(terms)))
                for term in terms:
                    for v in term:
                        o.write('%.10E\n' % v)
        cmv_file = 'DEFAULT'
        if cmv_values:
            cmv_file = 'h_' + name + '.cmv'
            with open(os.path.join(cases, cmv_file), 'w') as o:
                o.write('hidden %s\n' % name)
                for v in cmv_values:
                    o.write('%.10E\n' % v)
        with open(os.path.join(cases, 'h_' + name + '.ctl'), 'w') as o:
            o.write('DEFAULT\n%s\nh_%s.fly\nout/h_%s\n%s\n' % (cmv_file, name, name, rfv))
            agas = 1 if name in AGAS_ON else 0
            o.write(('45. 5. 3.\n16. 0. %d.\n' if coarse else '10. 5. 3.\n14.5 0. %d.\n') % agas)
            o.write('%.1f 200000.\n%d %d 0 0\n' % (DURATION_S.get(name, 5400.0) + 10.0, 1 if name in KVENT_ON else 0,
                                                   1 if name in KQ6_ON else 0))
        with open(os.path.join(cases, 'h_' + name + '.ctl')) as ctl:
            subprocess.run([os.path.join(work, 'bin', 'froude')], cwd=cases, stdin=ctl, check=True,
                           stdout=subprocess.DEVNULL)
        rows = [r for r in csv.DictReader(open(os.path.join(cases, 'out', 'h_' + name + '.csv')))
                if r['phase'].strip() == '1']
        dest = os.path.join(hidden_dir, name + '.csv')
        with open(dest, 'w') as o:
            o.write('# FROUDE (../shared/oracle) %s with hidden effect %s, noise-free, every 36 s;'
                    ' regenerate with tools/oracle_reference.py\n' % (deck, name))
            o.write('time_s,altitude_m\n')
            next_t = 0.0
            for r in rows:
                t = float(r['t_s'])
                if t > DURATION_S.get(name, 5400.0) + 1e-9:
                    break
                if t >= next_t - 1e-9:
                    o.write('%.2f,%.4f\n' % (t, float(r['alt_ft']) * FT))
                    next_t += 36.0
        print('wrote', os.path.relpath(dest))
