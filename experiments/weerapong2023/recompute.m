% recompute.m: the peaks of experiments/weerapong2023/recomputed.csv, from
% the paper's Tables 1-2 and its equations of motion (with the two typos of
% eqs. (4) and (9) corrected as doc/model.md says), by GNU Octave alone:
% nothing here reads wcfit's files or calls it.  The paper's own route:
% assemble M, C, K, solve (K - w^2 M + i w C) Y = F y0 on a fine grid,
% refine each peak with fminbnd.
%   octave-cli --no-gui experiments/weerapong2023/recompute.m
% prints series,peak,freq_hz for the masses 1-8 and the seat cushion
% (seat over frame), 0.5-15 Hz, rounded as recomputed.csv quotes them.

1;  % a script file, not a function file

% masses (kg), Tables 1-2: y1..y11
names = {'head', 'back', 'torso', 'thorax', 'diaphragm', 'abdomen', 'pelvis', ...
         'seat', 'frame', 'front_tire', 'rear_tire'};
m = [5.5 6.94 33.33 1.38 0.46 6.02 27.7 1.5 15 1.0 1.6];
% links [i j k c]: j = 0 is the ground (eqs. 3-13, k2 back-pelvis, k7
% pelvis-seat)
L = [1 2 53640 3651;     % k1, c1: head - back
     2 3 53640 3651;     % k32, c32: back - torso
     2 7 53640 3651;     % k2, c2: back - pelvis
     3 4 894.1 298;      % k3, c3: torso - thorax
     4 5 894.1 298;      % k4, c4: thorax - diaphragm
     5 6 894.1 298;      % k5, c5: diaphragm - abdomen
     6 7 894.1 298;      % k6, c6: abdomen - pelvis
     7 8 25500 378;      % k7, c7: pelvis - seat
     8 9 183200 1689;    % k8a, c8a: the foam cushion, seat - frame
     9 10 13400 700;     % k9f, c9f: frame - front tire
     9 11 74600 700;     % k9r, c9r: frame - rear tire
     10 0 60000 500;     % k10, c10: front tire - ground
     11 0 6000 500];     % k11, c11: rear tire - ground (as printed)
n = numel(m);
M = diag(m); K = zeros(n); C = zeros(n); kg = zeros(n, 1); cg = zeros(n, 1);
for r = 1:rows(L)
  i = L(r, 1); j = L(r, 2); k = L(r, 3); c = L(r, 4);
  K(i, i) += k; C(i, i) += c;
  if j == 0
    kg(i) += k; cg(i) += c;
  else
    K(j, j) += k; C(j, j) += c;
    K(i, j) -= k; K(j, i) -= k; C(i, j) -= c; C(j, i) -= c;
  end
end

function t = series_mag(f, s, M, K, C, kg, cg)
  w = 2 * pi * f;
  Y = (K - w^2 * M + 1i * w * C) \ (kg + 1i * w * cg);
  if s <= 8
    t = abs(Y(s));
  else
    t = abs(Y(8) / Y(9));  % the seat cushion: seat over frame
  end
end

f = 0.5:0.001:15;
printf('series,peak,freq_hz\n');
opt = optimset('TolX', 1e-12);
for s = 1:9
  t = arrayfun(@(x) series_mag(x, s, M, K, C, kg, cg), f);
  [~, k] = max(t);
  k = min(max(k, 2), numel(f) - 1);
  [fp, v] = fminbnd(@(x) -series_mag(x, s, M, K, C, kg, cg), f(k - 1), f(k + 1), opt);
  if s <= 8
    printf('%s,%.3f,%.3f\n', names{s}, -v, fp);
  else
    printf('seat_transmissibility,%.3f,%.2f\n', -v, fp);
  end
end
