<world><group><models>
<model file="quad.3d" /><model file="soup.txt" />
</models></group></world>