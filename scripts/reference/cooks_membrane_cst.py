#!/usr/bin/env python3
# An independent check of tests/verification/cooks_membrane_test.cpp (linear limit): Cook's
# membrane in plane stress and plane strain (E = 1, nu = 1/3, total shear force 1 on the far
# edge) with constant-strain triangles and a banded solver, in plain Python. Prints the vertical
# displacement at the middle of the loaded edge (48, 52), where the published 23.96 is read,
# and at the top corner (48, 60).
# usage: scripts/reference/cooks_membrane_cst.py 8 16 32 [64 128]   (128 takes about 3 min)
import sys, math
def solve(n, plane='stress'):
    E=1.0; nu=1/3
    if plane=='stress': c=E/(1-nu*nu); D=[[c,c*nu,0],[c*nu,c,0],[0,0,c*(1-nu)/2]]
    else:
        c=E/((1+nu)*(1-2*nu)); D=[[c*(1-nu),c*nu,0],[c*nu,c*(1-nu),0],[0,0,c*(1-2*nu)/2]]
    N=n+1
    def node(i,j): return i*N+j   # i along x (column), j along y -> bandwidth ~ 2N
    X=[0]*(N*N); Y=[0]*(N*N)
    for i in range(N):
        for j in range(N):
            u=i/n; v=j/n; x=48*u; yl=44*u; yh=44+16*u
            X[node(i,j)]=x; Y[node(i,j)]=yl+(yh-yl)*v
    ndof=2*N*N; bw=2*(N+2)
    K=[[0.0]*(bw+1) for _ in range(ndof)]  # K[r][c-r] upper band
    F=[0.0]*ndof
    tris=[]
    for i in range(n):
        for j in range(n):
            a,b,cc,d=node(i,j),node(i+1,j),node(i+1,j+1),node(i,j+1)
            tris+= [(a,b,cc),(a,cc,d)]
    for t in tris:
        x=[X[k] for k in t]; y=[Y[k] for k in t]
        A2=(x[1]-x[0])*(y[2]-y[0])-(x[2]-x[0])*(y[1]-y[0]); A=A2/2
        b=[y[1]-y[2],y[2]-y[0],y[0]-y[1]]; cq=[x[2]-x[1],x[0]-x[2],x[1]-x[0]]
        B=[[0]*6 for _ in range(3)]
        for k in range(3):
            B[0][2*k]=b[k]/A2; B[1][2*k+1]=cq[k]/A2; B[2][2*k]=cq[k]/A2; B[2][2*k+1]=b[k]/A2
        DB=[[sum(D[r][s]*B[s][q] for s in range(3)) for q in range(6)] for r in range(3)]
        ke=[[A*sum(B[s][p]*DB[s][q] for s in range(3)) for q in range(6)] for p in range(6)]
        dofs=[2*t[0],2*t[0]+1,2*t[1],2*t[1]+1,2*t[2],2*t[2]+1]
        for p in range(6):
            for q in range(6):
                r,cl=dofs[p],dofs[q]
                if cl>=r: K[r][cl-r]+=ke[p][q]
    # traction on right edge i=n: total 1 in y, edge length 16
    for j in range(n):
        a,b2=node(n,j),node(n,j+1)
        L=abs(Y[b2]-Y[a]); f=(1/16)*L/2
        F[2*a+1]+=f; F[2*b2+1]+=f
    fixed=set()
    for j in range(N): fixed.add(2*node(0,j)); fixed.add(2*node(0,j)+1)
    for r in fixed:
        for k in range(bw+1): K[r][k]=0.0
        for k in range(1,bw+1):
            if r-k>=0: K[r-k][k]=0.0
        K[r][0]=1.0; F[r]=0.0
    # banded LDL (Cholesky) 
    for r in range(ndof):
        piv=K[r][0]
        row=K[r]
        for k in range(1,bw+1):
            if r+k>=ndof: break
            v=row[k]
            if v==0: continue
            f=v/piv
            rk=K[r+k]
            for m in range(k,bw+1):
                if r+m>=ndof: break
                rk[m-k]-=f*row[m]
            F[r+k]-=f*F[r]
    U=[0.0]*ndof
    for r in range(ndof-1,-1,-1):
        s=F[r]
        for k in range(1,bw+1):
            if r+k<ndof: s-=K[r][k]*U[r+k]
        U[r]=s/K[r][0]
    return U[2*node(n,n//2)+1], U[2*node(n,n)+1]   # mid-edge, corner (n even)
for n in map(int, sys.argv[1:]):
    for plane in ('stress', 'strain'):
        mid, corner = solve(n, plane)
        print(n, 'plane', plane, 'mid-edge', mid, 'corner', corner, flush=True)
