<world><lights><light type="point" posX="3" /></lights><group><models>
    <model file="a.3d" texture="earth.jpg" diffR="0.5" diffG="0.25" diffB="1" />
</models></group></world>