<world><group><models>
<model file="models\tri.3d" />
</models></group></world>