## write_golden (FIS_PATH, GOLDEN_PATH, ROW_COUNT, KINDS, SEED, GRID_STEP)
##
## Evaluate the .fis system FIS_PATH with Octave's fuzzy-logic-toolkit (readfis, evalfis, defuzz)
## at ROW_COUNT inputs and write them and the outputs to GOLDEN_PATH, one row a line, %.17g.
##
## KINDS: cell array of per-output column kinds, written for every output in turn:
##   centroid, bisector, mom, som, lom   the toolkit's defuzz (x, mu, METHOD) of the aggregated
##                                       set evalfis returns, i.e. evalfis's own result for the
##                                       file's DefuzzMethod (checked here bit for bit)
##   centroid/point                      sum (x mu) / sum (mu) over the same 101 samples (MATLAB)
##   bisector/point                      first x_k with cumsum (mu) >= sum (mu) / 2 (MATLAB)
##   bisector/trapezoid                  first x_k whose trapezoid area from x_1 reaches half the
##                                       trapezoid total
##   bisector/point-tie,                 1 when a sample's cumulative area is within 1e-12 of
##   bisector/trapezoid-tie              the total from half (a symmetric set: the trapezoid
##                                       area up to its centre sample is half), so rounding
##                                       picks that sample or the next
##   nonzero                             1 when the aggregated set is above 0 at some sample
## The derived columns apply MATLAB's definitions to the toolkit's aggregated membership values,
## so the memberships stay the toolkit's while the arithmetic on them is the reference's.
##
## Inputs: the corners of the input box first, then uniform draws (rand state SEED), 15% of them
## up to a fifth of the range outside it; GRID_STEP > 0 snaps all of them to multiples of it.
## The toolkit refuses inputs outside the ranges (is_input_matrix); MATLAB's evalfis clamps them,
## and so does stiffis, so the clamped input goes to evalfis and the raw one into the golden.

function write_golden (fis_path, golden_path, row_count, kinds, seed, grid_step)
  fis = readfis (fis_path);
  ## The toolkit names MATLAB's probor algebraic_sum (the same a + b - ab).
  if (strcmp (fis.orMethod, "probor"))
    fis.orMethod = "algebraic_sum";
  endif
  if (strcmp (fis.aggMethod, "probor"))
    fis.aggMethod = "algebraic_sum";
  endif
  num_inputs = columns (fis.input);
  num_outputs = columns (fis.output);
  num_points = 101;

  inputs = draw_inputs (fis, row_count, seed, grid_step);
  values = zeros (row_count, num_outputs * numel (kinds));
  for r = 1 : row_count
    crisp = inputs(r, :);
    for j = 1 : num_inputs
      range = fis.input(j).range;
      crisp(j) = min (max (crisp(j), range(1)), range(2));
    endfor
    [output, ~, ~, fuzzy_output] = evalfis (crisp, fis, num_points);
    for o = 1 : num_outputs
      range = fis.output(o).range;
      x = linspace (range(1), range(2), num_points);
      mu = fuzzy_output(:, o)';
      own = defuzz (x, mu, fis.defuzzMethod);
      if (!isequaln (own, output(o)))
        error ("row %d output %d: defuzz (%.17g) is not evalfis (%.17g)", r, o, own, output(o));
      endif
      for c = 1 : numel (kinds)
        values(r, (o - 1) * numel (kinds) + c) = column_value (kinds{c}, x, mu);
      endfor
    endfor
  endfor

  fid = fopen (golden_path, "w");
  if (fid < 0)
    error ("cannot write %s", golden_path);
  endif
  [~, fis_file, fis_ext] = fileparts (fis_path);
  fprintf (fid, "# %s%s through Octave %s, fuzzy-logic-toolkit %s: evalfis with 101 points\n",
           fis_file, fis_ext, OCTAVE_VERSION (), toolkit_version ());
  fprintf (fid, "# written by tests/fuzzy/octave/regenerate; do not edit\n");
  fprintf (fid, "columns");
  for j = 1 : num_inputs
    fprintf (fid, " in:%s", fis.input(j).name);
  endfor
  for o = 1 : num_outputs
    for c = 1 : numel (kinds)
      fprintf (fid, " %s:%s", fis.output(o).name, kinds{c});
    endfor
  endfor
  fprintf (fid, "\nrows %d\n", row_count);
  row_format = [repmat("%.17g ", 1, num_inputs + columns (values) - 1) "%.17g\n"];
  fprintf (fid, row_format, [inputs values]');
  fclose (fid);
endfunction

function v = column_value (kind, x, mu)
  switch (kind)
    case {"centroid", "bisector", "mom", "som", "lom"}
      v = defuzz (x, mu, kind);
    case "centroid/point"
      v = sum (x .* mu) / sum (mu);
    case "bisector/point"
      v = first_reaching (x, cumsum (mu), sum (mu) / 2);
    case "bisector/trapezoid"
      ## The uniform step cancels: areas in units of the step.
      cells = (mu(1 : end - 1) + mu(2 : end)) / 2;
      v = first_reaching (x, [0 cumsum(cells)], sum (cells) / 2);
    case "bisector/point-tie"
      v = is_tie (cumsum (mu), sum (mu));
    case "bisector/trapezoid-tie"
      cells = (mu(1 : end - 1) + mu(2 : end)) / 2;
      v = is_tie ([0 cumsum(cells)], sum (cells));
    case "nonzero"
      v = any (mu > 0);
    otherwise
      error ("unknown column kind '%s'", kind);
  endswitch
endfunction

## x_k of the first k where cumulative >= half; NaN when nothing is above 0.
function v = first_reaching (x, cumulative, half)
  if (!(half > 0))
    v = NaN;
    return;
  endif
  v = x(find (cumulative >= half, 1));
endfunction

function v = is_tie (cumulative, total)
  v = total > 0 && any (abs (cumulative - total / 2) <= 1e-12 * total);
endfunction

function inputs = draw_inputs (fis, row_count, seed, grid_step)
  num_inputs = columns (fis.input);
  rand ("state", seed);
  inputs = zeros (row_count, num_inputs);
  corners = 2 ^ num_inputs;
  for j = 1 : num_inputs
    range = fis.input(j).range;
    width = range(2) - range(1);
    u = rand (row_count, 1);
    outside = rand (row_count, 1) < 0.15;
    beyond = 0.2 * width * rand (row_count, 1);
    below = rand (row_count, 1) < 0.5;
    column = range(1) + width * u;
    column(outside & below) = range(1) - beyond(outside & below);
    column(outside & !below) = range(2) + beyond(outside & !below);
    for k = 1 : min (corners, row_count)
      column(k) = range(1 + bitand (k - 1, 2 ^ (j - 1)) / 2 ^ (j - 1));
    endfor
    if (grid_step > 0)
      column = round (column / grid_step) * grid_step;
    endif
    inputs(:, j) = column;
  endfor
endfunction

function v = toolkit_version ()
  v = "?";
  for p = pkg ("list")
    if (strcmp (p{1}.name, "fuzzy-logic-toolkit"))
      v = p{1}.version;
    endif
  endfor
endfunction
