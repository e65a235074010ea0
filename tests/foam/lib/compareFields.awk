# compareFields.awk: compare the internalField of two OpenFOAM ascii field files.
#
#   awk -f compareFields.awk fileA fileB
#
# Prints "n maxAbsDiff maxAbs relDiff" where relDiff = maxAbsDiff / maxAbs
# (maxAbs over both files, all components); n = number of values compared.
# Prints "ERROR <why>" (and exits 1) on a size or format mismatch.
function parse(file, arr,    line, state, n, i, k, nf, tok)
{
    state = 0; n = 0
    while ((getline line < file) > 0)
    {
        if (state == 0)
        {
            if (line ~ /^internalField/)
            {
                if (line ~ /uniform/ && line !~ /nonuniform/)
                {
                    sub(/^internalField[ \t]+uniform[ \t]+/, "", line)
                    gsub(/[();]/, " ", line)
                    nf = split(line, tok, " ")
                    for (i = 1; i <= nf; i++) arr[++n] = tok[i] + 0
                    uniformFlag[file] = 1
                    break
                }
                state = 1
            }
        }
        else if (state == 1)
        {
            if (line ~ /^[0-9]+$/) { state = 2 }
        }
        else if (state == 2)
        {
            if (line ~ /^\($/) { state = 3 }
        }
        else if (state == 3)
        {
            if (line ~ /^\)/) break
            gsub(/[()]/, " ", line)
            nf = split(line, tok, " ")
            for (i = 1; i <= nf; i++) arr[++n] = tok[i] + 0
        }
    }
    close(file)
    return n
}
function abs(x) { return x < 0 ? -x : x }
BEGIN {
    na = parse(ARGV[1], A)
    nb = parse(ARGV[2], B)
    if (na == 0 || nb == 0) { print "ERROR no internalField values"; exit 1 }
    if (na != nb && !(ARGV[1] in uniformFlag) && !(ARGV[2] in uniformFlag))
    {
        print "ERROR size mismatch " na " vs " nb; exit 1
    }
    n = na > nb ? na : nb
    maxd = 0; maxa = 0
    for (i = 1; i <= n; i++)
    {
        a = (i in A) ? A[i] : A[1]
        b = (i in B) ? B[i] : B[1]
        d = abs(a - b)
        if (d > maxd) maxd = d
        if (abs(a) > maxa) maxa = abs(a)
        if (abs(b) > maxa) maxa = abs(b)
    }
    rel = maxa > 0 ? maxd / maxa : maxd
    printf "%d %.3e %.3e %.3e\n", n, maxd, maxa, rel
    exit 0
}
