% Checks the designs written by export_design against GNU Octave's control package:
% c2d (ZOH), dlqr (K within 1e-6, Riccati residuals < 1e-9 relative), place and acker.
% Usage: octave-cli check_design.m DESIGNS.m   (exits non-zero on the first failure)
pkg load control
args = argv();
source(args{1});
C_rel = @(a, b) max(abs(a(:) - b(:))) / max(1, max(abs(b(:))));
dare_residual = @(A, B, Q, R, X) norm(A' * X * A - X - A' * X * B * ((R + B' * X * B) \ (B' * X * A)) + Q, 'fro') / norm(X, 'fro');
for i = 1:numel(designs)
  d = designs{i};
  n = rows(d.Ac);
  sysd = c2d(ss(d.Ac, d.Bc, eye(n), zeros(n, 1)), d.Ts, 'zoh');
  e_zoh = max(C_rel(sysd.a, d.Phi), C_rel(sysd.b, d.Gam));
  % The integrator-augmented model, built in Octave from Octave's own c2d.
  A = [sysd.a, zeros(n, 1); d.Ts, zeros(1, n - 1), 1];
  B = [sysd.b; 0];
  [K, S, e] = dlqr(A, B, d.Q, d.R);
  e_k = C_rel(d.K, K);
  r_octave = dare_residual(A, B, d.Q, d.R, S);
  r_ours = dare_residual(A, B, d.Q, d.R, d.P);
  e_p = C_rel(d.P, S);
  Kp = place(A, B, d.poles);
  Ka = acker(A, B, d.poles);
  e_place = max(C_rel(d.Ksf, Kp), C_rel(d.Ksf, Ka));
  C = [1, zeros(1, n - 1)];
  La = acker(sysd.a', (C * sysd.a)', d.obs_poles)';
  e_l = C_rel(d.L, La);
  printf('design %d (%d states): zoh %.2e, K %.2e, P %.2e, residual ours %.2e octave %.2e, place/acker %.2e, L %.2e\n', ...
         i, n + 1, e_zoh, e_k, e_p, r_ours, r_octave, e_place, e_l);
  printf('  K      = %s\n  K_oct  = %s\n  Ksf    = %s\n', mat2str(d.K, 10), mat2str(K, 10), mat2str(d.Ksf, 10));
  if e_zoh > 1e-12, error('ZOH differs from c2d by %g', e_zoh); end
  if e_k > 1e-6, error('LQR gain differs from dlqr by %g', e_k); end
  if r_ours > 1e-9 || r_octave > 1e-9, error('Riccati residual too large'); end
  if e_place > 1e-6, error('pole-placement gain differs from place/acker by %g', e_place); end
  if e_l > 1e-6, error('observer gain differs from acker by %g', e_l); end
end
printf('all %d designs agree with Octave\n', numel(designs));
