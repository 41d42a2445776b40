#!/usr/bin/python3
"""Derive the closed-form Bailey-type rotor integrals of aero/BaileyRotor.cpp with sympy.

Hinge at the centre (optional spring: nu2), pitch-flap coupling K = tan(delta3), tip loss B
(lift on 0..B), uniform inflow lam (down), first-harmonic flapping, steady hub angular rates
pb, qb (about the wind-hub x and y axes, over Omega): the blade element moves up at
r (pb sin psi - qb cos psi), and the flap equation gains the gyroscopic -2 pb cos psi - 2 qb sin psi
(Lagrange's equation of a blade hinged at the centre in a hub turning at (p, q, 0); the hub's
angular acceleration and the products of rates with flapping are left out). Prints the flap matrix and
writes the C++ expressions to /tmp/bailey/gen.inc (g = gamma/2 is the flap equation's factor)."""
import sympy as sp
r,psi,mu,B,K,lam,th0,thtw,th1c,th1s = sp.symbols('r psi mu B K lam th0 thtw th1c th1s', real=True)
b0,b1c,b1s,gam,nu2,cd0,pb,qb = sp.symbols('b0 b1c b1s gam nu2 cd0 pb qb', real=True)
c,s = sp.cos(psi), sp.sin(psi)
beta = b0 + b1c*c + b1s*s
dbeta = sp.diff(beta,psi)
UT = r + mu*s
UP = lam + r*dbeta + mu*beta*c + r*(pb*s - qb*c)
theta = th0 + thtw*r + th1c*c + th1s*s - K*beta
F = sp.expand(UT**2*theta - UT*UP)   # normal force / (1/2 rho a c (OR)^2 R)
def avg(e):
    e = sp.expand(e)
    return sp.simplify(sp.integrate(e,(psi,0,2*sp.pi))/(2*sp.pi))
M = sp.integrate(sp.expand(F*r),(r,0,B))
M0 = avg(M); M1c = avg(2*M*c); M1s = avg(2*M*s)
# flap equations: nu2 b0 = gam M0; (nu2-1) b1c = gam M1c - 2 pb; (nu2-1) b1s = gam M1s - 2 qb
eqs = [sp.expand(nu2*b0 - gam*M0), sp.expand((nu2-1)*b1c - gam*M1c + 2*pb), sp.expand((nu2-1)*b1s - gam*M1s + 2*qb)]
A, rhs = sp.linear_eq_to_matrix(eqs, [b0,b1c,b1s])
print("A ="); 
for i in range(3): print([sp.factor(A[i,j]) for j in range(3)])
print("rhs =")
for i in range(3): print(sp.collect(sp.expand(rhs[i]), [th0,thtw,th1c,th1s,lam]))
# thrust: CT = sigma a/2 * T ; T = <int_0^B F dr>
T = avg(sp.integrate(F,(r,0,B)))
print("T =", sp.collect(sp.expand(T),[th0,thtw,th1c,th1s,lam,b0,b1c,b1s]))
# in-plane: Fx (drag direction) induced part a(UP UT theta - UP^2) and profile cd0 UT^2 (to tip)
Fx_i = sp.expand(UP*UT*theta - UP**2)
Fz = F
Q = avg(sp.integrate(sp.expand(Fx_i*r),(r,0,B)))
Q0 = avg(sp.integrate(sp.expand(UT**2*r),(r,0,1)))
print("Qi =", sp.collect(sp.expand(Q),[th0,thtw,lam]))
print("Q0 (x cd0/a) =", sp.simplify(Q0))
H = avg(sp.integrate(sp.expand(Fx_i*s - beta*Fz*c),(r,0,B)))
H0 = avg(sp.integrate(sp.expand(UT**2*s),(r,0,1)))
Y = avg(sp.integrate(sp.expand(-Fx_i*c - beta*Fz*s),(r,0,B)))
Y0 = avg(sp.integrate(sp.expand(-UT**2*c),(r,0,1)))
print("H0 =", H0, " Y0 =", Y0)
import pickle
sp.srepr
with open('/tmp/bailey/exprs.txt','w') as f:
    for name,e in [('A00',A[0,0]),('A01',A[0,1]),('A02',A[0,2]),('A10',A[1,0]),('A11',A[1,1]),('A12',A[1,2]),('A20',A[2,0]),('A21',A[2,1]),('A22',A[2,2]),
                   ('R0',rhs[0]),('R1',rhs[1]),('R2',rhs[2]),('T',T),('Q',Q),('H',H),('Y',Y)]:
        f.write(f"{name} = {sp.expand(e)}\n")

# ---- C++ emission (g = gamma/2 is the flap equation's factor) ----
g2 = sp.Symbol('g')  # g = gamma/2
sub = {gam: g2}
out = []
for i in range(3):
    for j in range(3):
        out.append(f"A[{i}][{j}] = {sp.ccode(sp.factor(A[i,j].subs(sub)))};")
for i in range(3):
    out.append(f"rhs[{i}] = {sp.ccode(sp.collect(sp.expand(rhs[i].subs(sub)),[th0,thtw,th1c,th1s,lam,pb,qb]))};")
out.append(f"T = {sp.ccode(sp.collect(sp.expand(T),[th0,thtw,th1c,th1s,lam,b0,b1c,b1s,pb,qb]))};")
out.append(f"Qi = {sp.ccode(sp.expand(Q))};")
out.append(f"Hi = {sp.ccode(sp.expand(H))};")
out.append(f"Yi = {sp.ccode(sp.expand(Y))};")
__import__('os').makedirs('/tmp/bailey', exist_ok=True); open('/tmp/bailey/gen.inc','w').write("\n".join(out)+"\n")
