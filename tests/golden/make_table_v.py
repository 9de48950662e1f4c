# Regenerates table_v.csv from ../shared/spec/table_v_clean.csv (run from the repo root).
import csv,re
rows=list(csv.DictReader(open('../shared/spec/table_v_clean.csv')))
out=open('tests/golden/table_v.csv','w',newline='')
out.write("""# Table V of Jayne & Wilkinson (1961), "Computer Results for Representative Trajectories",
# cleaned of OCR damage. One line per printed value. Provenance and flag meanings: README.md.
# flag: empty = printed value read as is; reconstructed = not legible, recomputed from
# E = V^2/2 + g0*Y; corrected = OCR damage repaired (ocr column holds the OCR text);
# suspect = printed value doubtful; inferred = not printed, inferred. t_flag = inferred when
# the T column is missing.
""")
w=csv.writer(out,lineterminator='\n')
w.writerow(['case','n_i','Tv','Um','T','t_flag','star','quantity','value','flag','ocr','note'])
for r in rows:
    fl={}
    for part in [p for p in r['flags'].split(';') if p]:
        if '=' in part:
            k,v=part.split('=',1)
        else:
            v=part
        fl.setdefault(k,[]).append(v)
    tflag='inferred' if 'T' in fl and fl['T'][0]=='inferred' else ''
    for q in ['V','Y','gamma','E','V_D']:
        val=r[q]; flag=''; ocr=''; note=''
        for f in fl.get(q,[]):
            if f.startswith('recon(V,Y)'):
                pass
            elif f.startswith('recon('):
                flag='reconstructed'; note='not legible in the OCR; from E = V^2/2 + g0*Y'
            elif f.startswith('OCR-fixed('):
                flag='corrected'; ocr=f[len('OCR-fixed('):-1]
            elif f.startswith('suspect('):
                flag='suspect'
                note={'Y':'off the error trend of its neighbours by 5e-5; the model (docs/reproduction.md) gives 190264.98: probably 190264.9 (a 6 read as 5); B V(86) is reconstructed from it'}[q]
            elif f.startswith('blank'):
                flag='inferred'; val='0'; note='blank in the table; the model gives exactly 0'
            elif f.startswith('8th digit lost'):
                flag='suspect'; ocr='86.04007'; note='an 8th digit is lost in the OCR; the model (docs/reproduction.md) gives 86.0400072: probably 86.040007'
            elif f.startswith('recon(V,Y)'):
                pass
            else:
                raise SystemExit('unknown flag '+f)
        if q=='E' and 'recon(V,Y)' in fl.get('E',[]):
            note='OCR 5 for 9 in the 3rd digit; 9 confirmed by E = V^2/2 + g0*Y'
        if not val:
            if q=='V_D' and r['case']=='B': continue
            raise SystemExit('empty '+str(r))
        if r['case']=='A' and r['T']=='45' and q=='gamma': note="OCR '61. 496942' (space only)"
        if r['case']=='A' and r['T']=='85' and q=='Y': note="OCR '330622. 30' (space only)"
        if r['case']=='C' and r['T']=='135' and q=='V': note='T printed 135 (not 139 as the 8-s pattern suggests); model agrees'
        if r['case']=='D' and r['T']=='52' and q=='V_D': note='stray space and point in the OCR'
        if ocr=='11379896.0' or ocr=='17223411.0': note='decimal point misread; 9 digits confirmed by E = V^2/2 + g0*Y'
        if ocr=='2213.8303': note='digit shift; the trend 12031.649 (T=22) .. 34644.219 (T=38) confirms'
        if ocr=='1.22137.53': note='stray point'
        if ocr=='6621.16994': note='extra digit; E = V^2/2 + g0*Y confirms 6621.6994'
        w.writerow([r['case'],r['n_i'],r['Tv'],r['Um'],r['T'],tflag,r['end_of_tilt'],q,val,flag,ocr,note])
