// What the colours and numbers mean: each measure's name, its symbol, which end is better and a
// short explanation in plain words (thesis references in brackets for those who want them).

export const LOWER_IS_BETTER = 'lower';
export const HIGHER_IS_BETTER = 'higher';

export const MEASURES = {
  vmi: {
    name: 'Viewpoint mutual information',
    symbol: 'VMI I(v,O)',
    better: LOWER_IS_BETTER,
    better_words: 'lower is a better view',
    explain: 'How much a viewpoint’s picture depends on where you stand: low VMI means the view shows the ' +
      'parts of the model in about the proportions the whole model has, so it is representative. The best ' +
      'views are the viewpoints of least VMI. (Thesis eq. 3.4.)',
  },
  saliency: {
    name: 'Viewpoint saliency',
    symbol: 'S(v)',
    better: HIGHER_IS_BETTER,
    better_words: 'higher shows more salient parts',
    explain: 'How much of the model’s distinctive detail a viewpoint sees: a viewpoint scores high when it ' +
      'sees polygons that look different from their neighbours’ (ears, handles, edges). (Thesis eq. 5.7.)',
  },
  unstability: {
    name: 'Viewpoint unstability',
    symbol: 'U(v)',
    better: LOWER_IS_BETTER,
    better_words: 'lower is a steadier view',
    explain: 'How much the picture changes when you move a little: low means the neighbouring viewpoints see ' +
      'nearly the same, so the view is stable. (Thesis eq. 3.10.)',
  },
  mesh_saliency: {
    name: 'Mesh saliency',
    symbol: 'S(o)',
    better: HIGHER_IS_BETTER,
    better_words: 'higher is more salient',
    explain: 'How much a part of the surface stands out from the parts around it, judged by how differently the ' +
      'viewpoints see it. Bright parts draw the eye. (Thesis eq. 5.6.)',
  },
  pmi: {
    name: 'Polygonal mutual information',
    symbol: 'PMI I(o,V)',
    better: HIGHER_IS_BETTER,
    better_words: 'higher is seen more selectively',
    explain: 'How much a polygon tells you about where the viewer stands: high when only a few viewpoints see ' +
      'it (a hidden or recessed part), low when it is seen alike from everywhere. (Thesis eq. 5.2.)',
  },
  ao: {
    name: 'Information-theoretic ambient occlusion',
    symbol: 'AO',
    better: HIGHER_IS_BETTER,
    better_words: 'lighter is more open',
    explain: 'Light and shade from the viewpoint channel: parts that are seen from many directions are light, ' +
      'parts tucked away (creases, insides) are dark. It is 1 minus the normalized PMI. (Thesis 6.1.)',
  },
  I_VO: {
    name: 'Mutual information of the channel',
    symbol: 'I(V,O)',
    explain: 'How much, on average, seeing the model from one viewpoint rather than another changes what you see, ' +
      'in bits. It is the average VMI over all viewpoints. (Thesis eq. 3.3.)',
  },
  H_O: {
    name: 'Entropy of the polygons',
    symbol: 'H(O)',
    explain: 'How evenly the whole sphere of viewpoints sees the model’s polygons, in bits: higher when many ' +
      'polygons are seen about equally.',
  },
  H_O_given_V: {
    name: 'Conditional entropy',
    symbol: 'H(O|V)',
    explain: 'What is left uncertain about which polygon you see once you know the viewpoint, in bits: ' +
      'H(O) − I(V,O). High for models whose every view shows many polygons.',
  },
  ratio: {
    name: 'Ratio of merged views',
    symbol: 'I(v̂,O)/I(V,O)',
    better: LOWER_IS_BETTER,
    better_words: 'lower means the views together show more',
    explain: 'After merging the first k best views into one “view”, how much of the channel’s information is still ' +
      'unexplained: it falls towards 0 as the views together show the whole model. Selection stops when it drops ' +
      'below the server’s threshold. (Thesis 4.1.)',
  },
  d: {
    name: 'Combined dissimilarity',
    symbol: 'D',
    better: LOWER_IS_BETTER,
    better_words: 'lower is more similar',
    explain: 'How different two models’ viewpoint spheres are after turning one onto the other as well as possible: ' +
      'a weighted sum of the distances of the descriptor’s spheres, each turned on its own (by default VKL, ' +
      'projected area, VE and unstability; the thesis used VMI and saliency). 0 means the same shape. (Thesis eq. 7.3.)',
  },
  d_vmi: {
    name: 'VMI sphere distance',
    symbol: 'D_VMI',
    better: LOWER_IS_BETTER,
    better_words: 'lower is more similar',
    explain: 'The distance between the two models’ VMI spheres once registered: do the models have their good ' +
      'and bad views in the same places? (Thesis eq. 7.1.)',
  },
  d_saliency: {
    name: 'Saliency sphere distance',
    symbol: 'D_saliency',
    better: LOWER_IS_BETTER,
    better_words: 'lower is more similar',
    explain: 'The distance between the two models’ viewpoint-saliency spheres once registered: are their salient ' +
      'parts seen from the same places? (Thesis eq. 7.2.)',
  },
};

/// "Viewpoint mutual information (VMI I(v,O))" etc.; the key itself when unknown.
export function measure_label(key) {
  const m = MEASURES[key];
  return m ? `${m.name} (${m.symbol})` : key;
}

/// true when a low value is the better end of the measure.
export const lower_is_better = (key) => (MEASURES[key] || {}).better === LOWER_IS_BETTER;
