#!/usr/bin/env python3
"""Evenly spaced samples (six decimals) of the shapes the Step 7 checks use:
Fibonacci sphere (2,000), torus 80 x 25 staggered rings (R = 1, r = 0.35),
two Fibonacci spheres of 1,000 at x = -1.5 and 1.5, Fibonacci hemisphere z >= 0
(1,500), Moebius strip 150 x 10 (centre radius 1, half width 0.3).
Usage: even_shapes.py OUT_DIR  -> OUT_DIR/{fsphere,ftorus,ftwo,fhemi,fmobius}.xyz
(docs/spec/step7.md, Measurements)."""
import os
import sys
import math
def fib(n, c=(0,0,0), hemi=False):
    g=math.pi*(3-math.sqrt(5)); out=[]
    m = 2*n if hemi else n
    for i in range(m):
        z=1-2*(i+0.5)/m
        if hemi and z < 0: continue
        r=math.sqrt(1-z*z); t=g*i
        out.append((c[0]+r*math.cos(t),c[1]+r*math.sin(t),c[2]+z))
    return out
def torus(nu,nv,R=1,r=0.35):
    out=[]
    for i in range(nu):
        for j in range(nv):
            u=2*math.pi*(i+0.5*(j%2))/nu; v=2*math.pi*j/nv
            out.append(((R+r*math.cos(v))*math.cos(u),(R+r*math.cos(v))*math.sin(u),r*math.sin(v)))
    return out
def mobius(nu,nw,w=0.3):
    out=[]
    for i in range(nu):
        for j in range(nw):
            u=2*math.pi*(i+0.5*(j%2))/nu; s=-w+2*w*j/(nw-1)
            out.append(((1+s*math.cos(u/2))*math.cos(u),(1+s*math.cos(u/2))*math.sin(u),s*math.sin(u/2)))
    return out
shapes={'fsphere':fib(2000),'ftorus':torus(80,25),'ftwo':fib(1000,(-1.5,0,0))+fib(1000,(1.5,0,0)),'fhemi':fib(1500,hemi=True),'fmobius':mobius(150,10)}
for k,v in shapes.items():
    with open(os.path.join(sys.argv[1], k + '.xyz'), 'w') as f:
        for p in v: f.write('%.6f %.6f %.6f\n'%p)
